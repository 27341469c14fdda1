// Filling the viewer template: the title, three.js and its controls, and the page's data go
// where the template's markers stand.

#include <stdexcept>
#include <string>
#include <vector>

#include "nidplan/util/markup.h"
#include "nidplan/view/trajectory_page.h"
#include "view_assets.h"

namespace nidplan::view {
namespace {

// Inside a <script> element only "</" could end it: in JSON "<\/" is the same text.
std::string escapeScriptEnd(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    out += s[i];
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/')
      out += '\\';
  }
  return out;
}

}  // namespace

std::string pageAround(const std::string& title, const std::string& data_json) {
  const std::vector<std::pair<std::string, std::string>> fills = {
      {"@TITLE@", util::escapeMarkup(title)},
      {"/*@THREE_JS@*/", assets::kThreeJs},
      {"/*@ORBIT_CONTROLS_JS@*/", assets::kOrbitControlsJs},
      {"@PAGE_DATA@", escapeScriptEnd(data_json)},
  };
  // the markers are sought in the template alone, never in what was put in
  const std::string tmpl = assets::kViewerTemplate;
  std::string out;
  out.reserve(tmpl.size() + data_json.size() + 1000000);
  std::size_t at = 0;
  while (true) {
    std::size_t next = std::string::npos;
    const std::pair<std::string, std::string>* fill = nullptr;
    for (const auto& f : fills) {
      const std::size_t p = tmpl.find(f.first, at);
      if (p < next) {
        next = p;
        fill = &f;
      }
    }
    if (fill == nullptr)
      break;
    out.append(tmpl, at, next - at);
    out += fill->second;
    at = next + fill->first.size();
  }
  out.append(tmpl, at, std::string::npos);
  return out;
}

}  // namespace nidplan::view
