// GET /: the single web page, shipped in the binary (server/web/index.html).
#include "web_page.h"

namespace cspace::server::internal {

const char* IndexHtml() {
  return
#include "index_html.inc"
      ;
}

}  // namespace cspace::server::internal
