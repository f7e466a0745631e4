#include "host/viewer/viewer_page.h"

#include <stdexcept>
#include <string_view>

#include "host/io/atomic_file.h"
#include "host/viewer/viewer_assets.h"

namespace odam::viewer {
namespace {

std::string html_escaped(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// JSON inside <script type="application/json">: a "<" only occurs inside strings, where \u003c
// means the same, and no "</script>" or "<!--" can end the element early.
std::string script_safe_json(const nlohmann::ordered_json& data) {
  const std::string text = data.dump();
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string_view slot_value(std::string_view name, const nlohmann::ordered_json& data, std::string& title,
                            std::string& json) {
  if (name == "title") return title = html_escaped(data.value("title", std::string("odam map")));
  if (name == "style") return assets::viewer_css;
  if (name == "three") return assets::three_js;
  if (name == "orbit_controls") return assets::orbit_controls;
  if (name == "three_licence") return assets::three_licence;
  if (name == "viewer") return assets::viewer_js;
  if (name == "data") return json = script_safe_json(data);
  throw std::logic_error("viewer/page.html: unknown slot {{" + std::string(name) + "}}");
}

}  // namespace

std::string viewer_page(const nlohmann::ordered_json& data) {
  // Slots are looked for in the template only, never in what fills them.
  const std::string_view page = assets::page_html;
  std::string out, title, json;
  size_t at = 0;
  for (size_t open; (open = page.find("{{", at)) != std::string_view::npos;) {
    const size_t close = page.find("}}", open);
    if (close == std::string_view::npos) throw std::logic_error("viewer/page.html: unclosed {{");
    out += page.substr(at, open - at);
    out += slot_value(page.substr(open + 2, close - open - 2), data, title, json);
    at = close + 2;
  }
  out += page.substr(at);
  return out;
}

void write_viewer_page(const std::filesystem::path& path, const nlohmann::ordered_json& data) {
  io::write_file_atomically(path, viewer_page(data));
}

}  // namespace odam::viewer
