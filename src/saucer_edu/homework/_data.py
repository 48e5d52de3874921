"""Question parameters of the homework sets (data only, no logic).

Each entry holds what a question is *about* (a robot, a gait, a frequency, a target), exactly
as the homework notebook states it; the reference answer is computed from these parameters at
build time by ``homework/answers.py`` (not installed), and only salted hashes of rounded values
reach the package (:mod:`saucer_edu.homework._table`). The design questions read their targets
and constraints from here at check time.

Fractions are written as strings (``"2/9"``) so that they are exact and do not appear as long
decimals. Kept as a Python module rather than a JSON file so that it always ships with the
package.
"""

from __future__ import annotations

#: The robot of homework 1, SI-like units [kg/m, kg m]. Not the robot of any lecture: the
#: lectures (notebook 7's check of the design guide, notebook 1's widget) compute λ₁, λ₂, Λ
#: and δ₂ of theirs and print them.
ROBOT_HW1 = {"M": 1.2, "m": 0.4, "mu1": 0.5, "mu2": 1.5, "J_body": 0.25, "J_fluid": 0.15, "j": 0.04}

#: The dimensionless robot of homeworks 2 and 3: ``Robot.from_lambdas(2/9, 1/9)``.
LAMBDAS_HW23 = ("2/9", "1/9")

PARAMS: dict[str, dict] = {
    # ---- hw1: the robot and Lambda ------------------------------------------------------
    "hw1.q1": {"robot": ROBOT_HW1},
    "hw1.q2": {"robot": ROBOT_HW1},
    "hw1.q3": {"robot": ROBOT_HW1},
    "hw1.q4": {"robot": ROBOT_HW1},
    "hw1.q5": {"g": [0.2, 0.5, 1.0, 2.5], "h": [0.4, 1.5, 2.0, 3.5, 6.0]},
    "hw1.q6": {"g": "3/10", "h": "3"},
    "hw1.q7": {"g": "1/2", "Lambda": "-1/10"},
    "hw1.q8": {"robot": ROBOT_HW1, "xi": "2/5", "eta": "3/10", "phi": "1/2"},
    # ---- hw2: zigzag ------------------------------------------------------------------
    "hw2.q1": {"lambdas": LAMBDAS_HW23, "psi": "3/10", "phi_hat": "6/5", "b": {"1": "1"}, "omega": "1"},
    # hw2 q2-q3: the smooth start of Example 3 with k = 5 (the answers depend only on k)
    "hw2.q2": {"lambdas": LAMBDAS_HW23, "omega": "1", "psi": "0", "zeta_hat": "1/2", "k": 5},
    "hw2.q3": {"lambdas": LAMBDAS_HW23, "omega": "1", "psi": "0", "zeta_hat": "1/2", "k": 5},
    "hw2.q4": {
        "psi": "3/5",
        "phi_hat": "2",
        "a": {"1": "3/10", "2": "1/2"},
        "b": {"1": "1", "2": "1/5", "3": "3/10"},
    },
    "hw2.q5": {
        "psi": "3/5",
        "phi_hat": "2",
        "a": {"1": "3/10", "2": "1/2"},
        "b": {"1": "1", "2": "1/5", "3": "3/10"},
        "lambdas": LAMBDAS_HW23,
    },
    "hw2.q6": {
        "psi": "3/5",
        "phi_hat": "2",
        "a": {"1": "3/10", "2": "1/2"},
        "b": {"1": "1", "2": "1/5", "3": "3/10"},
        "lambdas": LAMBDAS_HW23,
        "omega": "3",
    },
    "hw2.q7": {
        "lambdas": LAMBDAS_HW23,
        "omega": "2",
        "target": ["3/50", "0"],
        "rtol": "1/100",
        "max_zeta": "1",
        "max_phi_hat": "5/2",
    },
    "hw2.q8": {
        "lambdas": LAMBDAS_HW23,
        "omega": "1",
        "min_speed": "1/25",
        "max_energy_ratio": "9/20",
        "max_zeta": "1",
        "max_phi_hat": "5/2",
    },
    # ---- hw3: small amplitudes, tumbling, Example 6 -------------------------------------
    "hw3.q1": {"lambdas": LAMBDAS_HW23, "omega": "1", "psi": "3/10", "phi_hat": "1/10", "b1": "1/5"},
    "hw3.q2": {"phi_hat": "9/20"},  # not notebook 5's 0.3, whose error it prints
    "hw3.q3": {"mass_ratio": "1/2", "aspect": "1 + 2 eps", "phi_hat": "eps", "b1": "eps"},
    "hw3.q4": {"lambdas": LAMBDAS_HW23, "xi0": "3/10", "eta0": "2/5", "omega": "3/2"},
    "hw3.q5": {"xi0": "3/10", "eta0": "2/5", "omega": "3/2"},
    "hw3.q6": {"lambdas": LAMBDAS_HW23, "xi0": "3/10", "eta0": "2/5", "omega": "3/2"},
    "hw3.q7": {"mass_ratio": "1/2", "aspect": "2", "alpha": "1/2", "radius": "3/20", "frequency_hz": "3/2"},
    "hw3.q8": {
        "mass_ratio": "1/2",
        "aspect": "2",
        "alpha": "1/2",
        "b1": "1/5",
        "frequency_hz": "3/2",
        "distance": "10",
    },
    "hw3.q9": {"mass_ratio": "1/2", "aspect": "2", "alpha": "1/2", "radius": "3/20", "speed": "1/2"},
    # the app's mission mode, level 4 (saucer_edu.core.missions): dock facing a heading
    "hw3.q10": {"level": 4, "max_legs": 3},
}
