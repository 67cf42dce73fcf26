// Build-time facts about this copy of the page. `scripts/build-site` writes its own version of
// this file into the site it builds (e.g. `hasStudy = false` when docs/study/ is absent);
// served from www/ (scripts/demo, the browser test), scripts/serve.mjs mounts docs/study/ at
// study/.
export const hasStudy = true;
