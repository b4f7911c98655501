// Accessible names for the theme's icon buttons (WCAG 2.5.3, label in name).
// The search button shows "Search" and the shortcut Ctrl+K, but its aria-label
// is only "Search"; without the label its name is what it shows.  The
// colour-mode button holds three titled icons whose titles ("Light", "Dark",
// "System Settings") are not in its label "Color mode"; they are decoration,
// so they lose their titles and are hidden from assistive technology.  The theme builds these
// buttons, and Font Awesome swaps <i> for <svg>, after the page loads, so the
// fix is applied again whenever the page changes.
//
// Also: the "Show code cell source" toggles are labelled "Toggle hidden
// content", which is not what they show, so they lose the label and are named
// by their visible text; and the bibliography's entries take the role its list
// requires of them (listitem, where docutils writes the deprecated doc-biblioentry).
(function () {
  function fix() {
    document.querySelectorAll('summary[aria-label="Toggle hidden content"]').forEach(function (el) {
      el.removeAttribute("aria-label");
    });
    document.querySelectorAll('.citation-list[role="list"] > [role="doc-biblioentry"]').forEach(function (el) {
      el.setAttribute("role", "listitem");
    });
    document.querySelectorAll(".search-button__button[aria-label]").forEach(function (el) {
      el.removeAttribute("aria-label");
    });
    document.querySelectorAll(".theme-switch-button svg, .theme-switch-button i").forEach(function (el) {
      if (el.getAttribute("aria-hidden") !== "true") el.setAttribute("aria-hidden", "true");
      el.removeAttribute("title");
      el.removeAttribute("aria-labelledby");
      el.querySelectorAll("title").forEach(function (t) { t.remove(); });
    });
  }
  fix();
  document.addEventListener("DOMContentLoaded", fix);
  new MutationObserver(fix).observe(document.documentElement, { childList: true, subtree: true });
})();
