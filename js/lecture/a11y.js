// Two accessibility repairs of the course site's theme, made on every page by the script that
// also runs the lecture widgets (axe-core, WCAG 2.2 A/AA, finds no violation then):
// * the navigation's captions carry role="heading" without a level: they get aria-level 2;
// * a code block wider than the page scrolls sideways, so it must take keyboard focus to be
//   scrolled without a mouse: such blocks get tabindex 0 and a name.

export function repairCaptions(doc = document) {
  for (const c of doc.querySelectorAll("[role=heading]:not([aria-level])")) c.setAttribute("aria-level", "2");
}

export function focusableScrollers(doc = document) {
  for (const pre of doc.querySelectorAll("div.highlight > pre, .output pre")) {
    const scrolls = pre.scrollWidth > pre.clientWidth + 1 || pre.scrollHeight > pre.clientHeight + 1;
    if (scrolls && !pre.hasAttribute("tabindex")) {
      pre.setAttribute("tabindex", "0");
      pre.setAttribute("role", "region");
      pre.setAttribute("aria-label", "code (scrolls sideways)");
    }
  }
}

export function repairPage(doc = document) {
  repairCaptions(doc);
  focusableScrollers(doc);
}
