// map.html's assembly: every slot of viewer/page.html filled, and data that holds "</script>"
// or markup neither ends its script element early nor changes on the way through.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "host/viewer/viewer_page.h"

namespace odam::viewer {
namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ViewerPage, DataWithMarkupStaysData) {
  const nlohmann::ordered_json data = {{"title", "a</script><b>&\"x\""}, {"objects", {{{"class", "<!-- chair -->"}}}}};
  const std::string page = viewer_page(data);
  for (const char* slot :
       {"{{title}}", "{{style}}", "{{three}}", "{{orbit_controls}}", "{{three_licence}}", "{{viewer}}", "{{data}}"})
    EXPECT_EQ(page.find(slot), std::string::npos) << slot;
  // three.js, its controls, the data and the viewer: four script elements, four ends.
  EXPECT_EQ(count(page, "<script"), 4u);
  EXPECT_EQ(count(page, "</script>"), 4u);
  EXPECT_NE(page.find("<title>a&lt;/script&gt;&lt;b&gt;&amp;&quot;x&quot; · odam map</title>"), std::string::npos);
  const std::string open = "<script type=\"application/json\" id=\"odam-data\">";
  const size_t from = page.find(open) + open.size();
  EXPECT_EQ(nlohmann::ordered_json::parse(page.substr(from, page.find("</script>", from) - from)), data);
  // The licence of the bundled three.js is in the page.
  EXPECT_NE(page.find("three.js r111"), std::string::npos);
  EXPECT_NE(page.find("Permission is hereby granted, free of charge"), std::string::npos);
}

}  // namespace
}  // namespace odam::viewer
