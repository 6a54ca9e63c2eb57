#pragma once
// Internal: the web page served at "/" (plain HTML and JS, no CDN).

namespace cspace::server::internal {

// The text of server/web/index.html, embedded at build time.
const char* IndexHtml();

}  // namespace cspace::server::internal
