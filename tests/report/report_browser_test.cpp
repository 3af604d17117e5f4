// The HTML report opens offline in headless Chromium with no script errors and no broken
// images, shows every section with plots wide enough to read (and a screenshot for a person);
// HTML helpers against published values; bad input.
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "photogonio/core/error.h"
#include "photogonio/report/gnuplot.h"
#include "photogonio/report/html.h"
#include "photogonio/report/report.h"
#include "report_fixture.h"
#include "support/test_support.h"

namespace photogonio::report {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Html, Base64MatchesRfc4648TestVectors) {
  // RFC 4648 §10.
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(html_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
}

// The page with a probe script injected first in <head>: it records window errors, console
// errors and images that failed to decode into <pre id="test-errors">, the sections present
// into <pre id="test-sections">, and the displayed width (CSS px) of every plot and the
// displayed/natural width of every render into <pre id="test-sizes">.
std::string with_probe(const std::string& html) {
  const std::string probe = R"(<script>
window.__errs = [];
window.addEventListener('error', function (e) { window.__errs.push('error: ' + (e.message || (e.target && e.target.alt) || 'resource')); }, true);
var __ce = console.error; console.error = function () { window.__errs.push('console.error: ' + Array.prototype.join.call(arguments, ' ')); };
window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images);
  imgs.forEach(function (i) { if (!(i.complete && i.naturalWidth > 0)) window.__errs.push('broken image: ' + i.alt); });
  var out = function (id, text) { var d = document.createElement('pre'); d.id = id; d.textContent = text; document.body.appendChild(d); };
  var ids = Array.prototype.map.call(document.querySelectorAll('section[id]'), function (s) { return s.id; });
  var plots = Array.prototype.map.call(document.querySelectorAll('figure.plot'), function (f) {
    var i = f.querySelector('img'); var c = f.querySelector('figcaption');
    return 'plot ' + (i ? Math.round(i.getBoundingClientRect().width) : 0) + ' ' + (c && c.textContent.length > 10 ? 'captioned' : 'bare'); });
  var renders = Array.prototype.map.call(document.querySelectorAll('figure.render img'), function (i) {
    return 'render ' + Math.round(i.getBoundingClientRect().width) + ' ' + i.naturalWidth; });
  out('test-errors', window.__errs.join('\n'));
  out('test-images', 'images=' + imgs.length);
  out('test-sections', ids.join(' '));
  out('test-sizes', plots.concat(renders).join('\n'));
});
</script>)";
  const auto head = html.find("<head>");
  return html.substr(0, head + 6) + probe + html.substr(head + 6);
}

// The text of <pre id="ID"> in a dumped DOM.
std::string pre_text(const std::string& dom, const std::string& id) {
  const std::string open = "<pre id=\"" + id + "\">";
  const auto a = dom.find(open);
  if (a == std::string::npos) return "";
  const auto b = dom.find("</pre>", a);
  return dom.substr(a + open.size(), b - a - open.size());
}

// Where tests leave files for a person to look at: $PHOTOGONIO_TEST_OUTPUT, else
// ./test-output (the build's tests folder under ctest), one folder per test.
fs::path test_output(const std::string& name) {
  const char* env = std::getenv("PHOTOGONIO_TEST_OUTPUT");
  const fs::path dir = (env && *env ? fs::path(env) : fs::current_path() / "test-output") / name;
  fs::create_directories(dir);
  return dir;
}

std::string chromium(const fs::path& profile) {
  return "/usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-background-networking "
         "--disable-component-update --disable-sync --no-first-run --hide-scrollbars --user-data-dir='" +
         profile.string() + "' --window-size=1400,1800 --virtual-time-budget=10000 ";
}

TEST(ReportBrowser, OpensOfflineInHeadlessChromiumWithEverySectionWidePlotsAndNoErrors) {
  if (!fs::exists("/usr/bin/chromium")) GTEST_SKIP() << "chromium is not installed";
  ASSERT_TRUE(have_gnuplot());
  const auto dir = test::temp_dir("report-run");
  testing::write_synthetic_run(dir);
  const auto out = test::temp_dir("report-out") / "report.html";
  ReportOptions o;
  o.render_size_px = 48;
  o.render_spp = 4;
  const auto summary = write_report(dir, out, o);
  EXPECT_EQ(summary.fits, 2u);
  EXPECT_TRUE(summary.study);
  // sensitivities, ColorChecker, coverage, 3 lights' curves, u'v', 2 study metrics, comparison,
  // residuals
  EXPECT_GE(summary.plots, 11u);
  EXPECT_EQ(summary.renders, 2u);
  const std::string html = slurp(out);
  // Self-contained: no external resources of any kind.
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("@media print"), std::string::npos);

  const fs::path probe_page = out.parent_path() / "probe.html";
  std::ofstream(probe_page) << with_probe(html);
  const fs::path profile = test::temp_dir("chromium-profile");
  const fs::path dom = out.parent_path() / "dom.html";
  const std::string cmd = chromium(profile) + "--dump-dom 'file://" + probe_page.string() + "' >'" +
                          dom.string() + "' 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string page = slurp(dom);
  ASSERT_NE(page.find("<pre id=\"test-errors\">"), std::string::npos) << "the probe did not run";
  EXPECT_EQ(pre_text(page, "test-errors"), "");
  std::string sections;
  for (const auto& id : report_sections()) sections += (sections.empty() ? "" : " ") + id;
  EXPECT_EQ(pre_text(page, "test-sections"), sections);
  EXPECT_GE(std::atoi(pre_text(page, "test-images").c_str() + 7), 13);  // 11 plots and 2 renders decoded
  // Every plot displays at least 600 CSS px wide in a 1400 px window and has a caption; every
  // render at least at its natural size.
  std::istringstream sizes(pre_text(page, "test-sizes"));
  std::string kind;
  std::size_t plots = 0, renders = 0;
  while (sizes >> kind) {
    if (kind == "plot") {
      int width = 0;
      std::string caption;
      sizes >> width >> caption;
      EXPECT_GE(width, 600) << "plot " << plots;
      EXPECT_EQ(caption, "captioned") << "plot " << plots;
      ++plots;
    } else {
      int shown = 0, natural = 0;
      sizes >> shown >> natural;
      EXPECT_GE(shown, natural) << "render " << renders;
      ++renders;
    }
  }
  EXPECT_EQ(plots, summary.plots);
  EXPECT_EQ(renders, summary.renders);
  // A screenshot of the page as a person sees it, for looking at.
  const fs::path shot = test_output("ReportBrowser") / "report.png";
  fs::remove(shot);
  const std::string shoot = chromium(profile) + "--screenshot='" + shot.string() + "' 'file://" +
                            out.string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(shoot.c_str()), 0);
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_EQ(slurp(shot).substr(1, 3), "PNG");
  fs::remove_all(profile);
}

TEST(Report, RefusesADirectoryThatIsNotARunAndAnExistingOutputWithoutForce) {
  const auto empty = test::temp_dir("report-empty");
  EXPECT_THROW(write_report(empty, empty / "r.html"), InputError);
  EXPECT_THROW(write_report(empty / "missing", empty / "r.html"), InputError);
  EXPECT_FALSE(fs::exists(empty / "r.html"));
  const auto dir = test::temp_dir("report-run2");
  testing::write_synthetic_run(dir);
  ReportOptions o;
  o.render = false;
  std::ofstream(dir / "existing.html") << "keep";
  EXPECT_THROW(write_report(dir, dir / "existing.html", o), InputError);
  EXPECT_EQ(slurp(dir / "existing.html"), "keep");
  o.force = true;
  const auto s = write_report(dir, dir / "existing.html", o);
  EXPECT_EQ(s.renders, 0u);
  EXPECT_NE(slurp(dir / "existing.html").find("<section id=\"renders\""), std::string::npos);
}

}  // namespace
}  // namespace photogonio::report
