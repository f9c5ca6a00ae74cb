// The viewer page is self-contained and carries the result intact. (That it runs is checked in
// a real browser by tests/viewer.)
#include <gtest/gtest.h>

#include "plot/plot_test_support.hpp"
#include "sentinel/error.hpp"
#include "sentinel/plot.hpp"

namespace sentinel {
namespace {

const std::string kDataOpen = R"(<script type="application/json" id="sentinel-result">)";

/// The JSON text embedded in the page.
std::string embedded_json(const std::string& page) {
  const std::size_t start = page.find(kDataOpen);
  if (start == std::string::npos) return "";
  const std::size_t from = start + kDataOpen.size();
  return page.substr(from, page.find("</script>", from) - from);
}

TEST(ViewerHtml, EmbedsTheResultIntact) {
  const nlohmann::json result = plot_test::planner_result(3, 40);
  const std::string page = viewer_html(result);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(nlohmann::json::parse(embedded_json(page)), result);
}

TEST(ViewerHtml, NeedsNothingFromTheNetwork) {
  const std::string page = viewer_html(plot_test::played_result(2));
  for (const char* external :
       {"http://", "https://", "//cdn", "<link", "src=", "@import", "url(", "@font-face"})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  EXPECT_NE(page.find("<canvas"), std::string::npos);
  EXPECT_NE(page.find("id=\"errors\""), std::string::npos);
  EXPECT_NE(page.find("id=\"selftest\""), std::string::npos);
}

TEST(ViewerHtml, TextInTheResultCannotEndTheDataBlock) {
  nlohmann::json result = plot_test::played_result(1);
  result["note"] = "</script><script>alert('x')</script><!--";
  const std::string page = viewer_html(result);
  const std::string json = embedded_json(page);
  EXPECT_EQ(json.find('<'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(json)["note"], result["note"]);
}

TEST(ViewerHtml, MalformedResultsAreInputErrors) {
  nlohmann::json result = plot_test::played_result(2);
  result.erase("trajectory");
  try {
    viewer_html(result);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "trajectory");
  }
  nlohmann::json bad_tree = plot_test::planner_result(2, 20);
  bad_tree["tree"]["nodes"][4]["parent"] = "root";
  EXPECT_THROW(viewer_html(bad_tree), InputError);
  EXPECT_THROW(viewer_html(nlohmann::json(3)), InputError);
}

}  // namespace
}  // namespace sentinel
