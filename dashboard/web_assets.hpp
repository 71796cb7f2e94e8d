// The page's files (web/), compiled into the binary by embed_web.cmake: nothing is fetched
// from elsewhere at run time.
#pragma once

#include <span>
#include <string_view>

namespace saycan::dashboard {

struct WebAsset {
  std::string_view path;          // "/", "/dashboard.js", ...
  std::string_view content_type;  // "text/html; charset=utf-8", ...
  std::string_view body;
};

std::span<const WebAsset> web_assets();

}  // namespace saycan::dashboard
