"""The only place where saucer_edu touches a framework's private internals.

One module per framework. Every other module of the package uses public APIs only; each
adapter has a test that fails loudly, naming the installed version, when the internals it
relies on change (``tests/adapters/``).
"""
