// embed.html's guard: a classic script (not a module), so it runs where the frame's module
// scripts cannot load. A classic script is fetched without CORS; a module script needs
// Access-Control-Allow-Origin when it comes from another origin, which is every script of a
// frame sandboxed with `allow-scripts` (origin "null"). When the module (or one of its imports)
// fails to load, nothing of embed.js runs; this script then fetches the module's address again
// to find out why, and shows the cause and the fix in place of the scene (README, "Embedding",
// "When loading fails"). It changes nothing when the module loads.
(function () {
  'use strict';
  var shown = false;
  var CORS_FIX = 'The host of the playground must send the header "Access-Control-Allow-Origin: *" with the files of its folder (GitHub Pages does), or this page must come from the same origin as the playground.';
  var MISSING_FIX = 'Copy the whole dist/ folder of `make build` to the host, assets/ included, and keep its files together.';

  function diagnose(url) {
    var what = "The playground's script " + url;
    return fetch(url, { cache: 'no-store' }).then(
      function (response) {
        var type = (response.headers.get('Content-Type') || '').split(';')[0].trim().toLowerCase();
        if (!response.ok) return ['http', what + ' could not be loaded: the server answered ' + response.status + ' ' + response.statusText + '.', MISSING_FIX];
        if (!/^(text|application)\/(javascript|ecmascript|x-javascript)$/.test(type)) {
          return ['mime', what + ' could not be loaded: the server sent Content-Type ' + (type || 'none') + '; a module script must be sent as text/javascript.', 'The host must send .js files with "Content-Type: text/javascript".'];
        }
        return ['start', what + ' was loaded, but the scene did not start.', 'Reload the page; if this stays, see the browser console.'];
      },
      function () {
        return fetch(url, { mode: 'no-cors', cache: 'no-store' }).then(
          function () {
            var where = self.origin === 'null' ? 'this frame (sandboxed, so its origin is "null" and every file is a cross-origin fetch)' : 'this page (origin ' + self.origin + ')';
            return ['cors', what + ' was blocked by CORS: the server did not send Access-Control-Allow-Origin, which ' + where + ' needs.', CORS_FIX];
          },
          function () {
            return ['network', what + ' could not be fetched: the server did not answer (offline, or a wrong address).', 'Check the connection, and that the playground is served at that address.'];
          },
        );
      },
    );
  }

  function text(tag, className, content) {
    var node = document.createElement(tag);
    node.className = className;
    node.textContent = content;
    return node;
  }

  function show(found) {
    var root = document.getElementById('scene-root');
    if (!root || document.documentElement.dataset.ready === 'true') return;
    var box = document.createElement('div');
    box.className = 'load-failure';
    box.setAttribute('role', 'alert');
    box.dataset.loadFailure = found[0];
    // The styles may not have loaded either (they come from the same host): plain, readable
    // styles through the CSSOM, which the page's CSP allows.
    box.style.cssText = 'font: 16px/1.45 system-ui, sans-serif; margin: 1rem; padding: 0.8rem 1rem; border: 2px solid #a4161a; border-radius: 0.6rem; background: #fde8e8; color: #3a0d0f; overflow-wrap: anywhere';
    var fix = text('p', 'load-failure-fix', found[2]);
    var strong = document.createElement('strong');
    strong.textContent = 'Fix: ';
    fix.prepend(strong);
    box.append(text('p', 'load-failure-title', 'This scene of Quaternion Playground could not start.'), text('p', 'load-failure-cause', found[1]), fix);
    root.replaceChildren(box);
    console.error(found[1] + ' ' + found[2]);
  }

  // A module script that fails to load fires `error` at its element; it does not bubble, so
  // listen in the capture phase, before the parser reaches the module script.
  window.addEventListener(
    'error',
    function (event) {
      var target = event.target;
      if (shown || !target || target.tagName !== 'SCRIPT' || target.type !== 'module') return;
      shown = true;
      var url = target.src;
      // The entry first, then each module it imports (listed as modulepreload links): the
      // first that fails says why.
      var urls = [url];
      document.querySelectorAll('link[rel="modulepreload"]').forEach(function (link) {
        urls.push(link.href);
      });
      var next = function (i) {
        return diagnose(urls[i]).then(function (found) {
          return found[0] === 'start' && i + 1 < urls.length ? next(i + 1) : found;
        });
      };
      next(0).then(function (found) {
        if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', function () { show(found); });
        else show(found);
      });
    },
    true,
  );
})();
