// Types for \`make lint\` (tsc -p web/jsconfig.json) that no module declares: Vite's
// \`import.meta.env\`, and the hooks the pages leave on \`window\` for the end-to-end tests.
/// <reference types="vite/client" />

interface Window {
  /** The playground shell (app.js, embed.js): the mounted scene, for the tests. */
  __qp?: unknown;
  /** The bench page (bench.js). */
  __bench?: unknown;
  /** The example course page (course.js). */
  __course?: unknown;
}
