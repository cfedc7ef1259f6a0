#include "aerie/fdm/xml.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <sys/stat.h>
#include <unistd.h>

#include "test_data.hpp"

namespace aerie::fdm {
namespace {

TEST(XmlDocument, MapsNodesToLines) {
  LoadReport report;
  XmlDocument doc = XmlDocument::load_string("<a>\n  <b/>\n\n  <c>1</c>\n</a>\n", "t.xml", report);
  ASSERT_TRUE(doc.ok()) << report.format();
  EXPECT_EQ(doc.line_of(doc.root()), 1);
  EXPECT_EQ(doc.line_of(doc.root().child("b")), 2);
  EXPECT_EQ(doc.line_of(doc.root().child("c")), 4);
  EXPECT_EQ(doc.where(doc.root().child("c")), "t.xml:4: <c>");
}

TEST(XmlDocument, NodesSurviveMove) {
  LoadReport report;
  XmlDocument a = XmlDocument::load_string("<a>\n<b>2</b></a>", "m.xml", report);
  pugi::xml_node b = a.root().child("b");
  XmlDocument moved = std::move(a);
  EXPECT_EQ(moved.where(b), "m.xml:2: <b>");
  EXPECT_EQ(number(b, moved, report), 2.0);
}

TEST(XmlDocument, ParseErrorNamesLineAndColumn) {
  LoadReport report;
  XmlDocument doc = XmlDocument::load_string("<a>\n  <b>\n</a>\n", "bad.xml", report);
  EXPECT_FALSE(doc.ok());
  EXPECT_FALSE(doc.root());
  ASSERT_TRUE(report.has_errors());
  EXPECT_EQ(report.diagnostics()[0].where.rfind("bad.xml:3:", 0), 0U) << report.format();
}

TEST(XmlDocument, MissingFileIsAnError) {
  LoadReport report;
  XmlDocument doc = XmlDocument::load_file("/nonexistent/dir/x.xml", report);
  EXPECT_FALSE(doc.ok());
  EXPECT_TRUE(report.mentions("cannot open"));
  EXPECT_EQ(report.diagnostics()[0].where, "/nonexistent/dir/x.xml");
}

// As the EDL reader: a device never ends and a FIFO blocks, so only regular files are read, and
// none larger than the limit (a sparse 100 MB file costs no disk).
TEST(XmlDocument, RefusesWhatIsNotARegularFileOrTooLarge) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("aerie_xml_limits_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path fifo = dir / "fifo.xml", big = dir / "big.xml", small = dir / "a.xml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::ofstream(big) << "<a/>";
  std::filesystem::resize_file(big, 100u << 20);
  std::ofstream(small) << "<a/>";
  for (const std::filesystem::path& p : {std::filesystem::path("/dev/zero"), fifo, dir}) {
    LoadReport report;
    EXPECT_FALSE(XmlDocument::load_file(p, report).ok());
    ASSERT_EQ(report.error_count(), 1U) << p;
    EXPECT_EQ(report.diagnostics()[0].where, p.string());
    EXPECT_EQ(report.diagnostics()[0].message, "cannot read: not a regular file");
  }
  LoadReport a, b, c;
  EXPECT_FALSE(XmlDocument::load_file(big, a).ok());
  EXPECT_EQ(a.format(),
            big.string() + ": error: cannot read: larger than the limit of 67108864 bytes\n");
  EXPECT_FALSE(XmlDocument::load_file(small, b, 3).ok());
  EXPECT_TRUE(b.mentions("larger than the limit of 3 bytes")) << b.format();
  EXPECT_TRUE(XmlDocument::load_file(small, c).ok()) << c.format();
  std::filesystem::remove_all(dir);
}

TEST(XmlDocument, LoadsTheRascalReferenceModel) {
  LoadReport report;
  XmlDocument doc = XmlDocument::load_file(testing::reference_model_path(), report);
  ASSERT_TRUE(doc.ok()) << report.format();
  EXPECT_STREQ(doc.root().name(), "fdm_config");
  EXPECT_GT(doc.line_of(doc.root().child("flight_control")), 100);
}

XmlDocument parse(const char* text, LoadReport& report) {
  return XmlDocument::load_string(text, "u.xml", report);
}

TEST(Units, ConvertsAsJsbsimTable) {
  LoadReport report;
  XmlDocument doc = parse(
      R"(<r><a unit="M">2</a><b unit="IN">24</b><c unit="DEG">90</c><d unit="KTS">10</d>
         <e>7.5</e><f unit="SLUG*FT2">1</f><g unit="WATTS">1000</g><h unit="M2">1</h></r>)",
      report);
  const pugi::xml_node r = doc.root();
  EXPECT_DOUBLE_EQ(number_as(r.child("a"), "FT", doc, report), 2 * 3.2808399);
  EXPECT_DOUBLE_EQ(number_as(r.child("b"), "FT", doc, report), 2.0);
  EXPECT_DOUBLE_EQ(number_as(r.child("b"), "M", doc, report), 24 / 12.0 / 3.2808399);
  EXPECT_DOUBLE_EQ(number_as(r.child("c"), "RAD", doc, report), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(number_as(r.child("d"), "FT/SEC", doc, report), 16.878098571);
  EXPECT_DOUBLE_EQ(number_as(r.child("e"), "FT", doc, report), 7.5);  // no unit: as is
  EXPECT_DOUBLE_EQ(number_as(r.child("f"), "KG*M2", doc, report), 1.35594);
  EXPECT_DOUBLE_EQ(number_as(r.child("g"), "HP", doc, report), 1.341022);
  EXPECT_DOUBLE_EQ(number_as(r.child("h"), "FT2", doc, report), 3.2808399 * 3.2808399);
  EXPECT_FALSE(report.has_errors()) << report.format();
}

TEST(Units, UnknownOrIncompatibleUnitsAreErrors) {
  LoadReport report;
  XmlDocument doc = parse("<r>\n<a unit=\"FURLONG\">2</a>\n<b unit=\"KG\">3</b></r>", report);
  EXPECT_EQ(number_as(doc.root().child("a"), "FT", doc, report), 2.0);
  ASSERT_EQ(report.error_count(), 1U);
  EXPECT_EQ(report.diagnostics()[0].where, "u.xml:2: <a>");
  EXPECT_TRUE(report.mentions("FURLONG"));
  EXPECT_EQ(number_as(doc.root().child("b"), "FT", doc, report), 3.0);
  EXPECT_EQ(report.error_count(), 2U);
  EXPECT_TRUE(report.mentions("cannot be converted to FT"));
}

TEST(Units, BadNumbersAreErrors) {
  LoadReport report;
  XmlDocument doc = parse("<r><a>1.5x</a><b>  </b><c> +2e3 </c></r>", report);
  EXPECT_EQ(number(doc.root().child("a"), doc, report), 0.0);
  EXPECT_EQ(number(doc.root().child("b"), doc, report), 0.0);
  EXPECT_EQ(report.error_count(), 2U);
  EXPECT_EQ(number(doc.root().child("c"), doc, report), 2000.0);
  EXPECT_EQ(report.error_count(), 2U);
}

TEST(Units, NonFiniteNumbersAreErrorsAtTheirElement) {
  LoadReport report;
  XmlDocument doc = parse(
      "<r>\n<a>nan</a>\n<b>-inf</b>\n<c>1e999</c>\n<d>infinity</d>\n<e unit=\"M\">1e308</e>\n"
      "<f unit=\"IN\"><x>1</x><y>NaN</y></f></r>",
      report);
  for (const char* name : {"a", "b", "c", "d"}) {
    EXPECT_EQ(number(doc.root().child(name), doc, report), 0.0) << name;
  }
  EXPECT_EQ(number_as(doc.root().child("e"), "IN", doc, report), 0.0);  // 1e308 m is no double
  EXPECT_EQ(triplet_as(doc.root().child("f"), "FT", doc, report).y, 0.0);
  ASSERT_EQ(report.error_count(), 6U) << report.format();
  EXPECT_EQ(report.diagnostics()[0].where, "u.xml:2: <a>");
  EXPECT_EQ(report.diagnostics()[0].message, "expected a finite number, but got \"nan\"");
  EXPECT_EQ(report.diagnostics()[2].where, "u.xml:4: <c>");
  EXPECT_EQ(report.diagnostics()[4].where, "u.xml:6: <e>");
  EXPECT_TRUE(report.mentions("out of the range of a double"));
  EXPECT_EQ(report.diagnostics()[5].where, "u.xml:7: <y>");
  double v = 0.0;
  EXPECT_EQ(parse_number_text("+2.5e1", v), NumberText::kFinite);
  EXPECT_EQ(v, 25.0);
  EXPECT_EQ(parse_number_text("inf", v), NumberText::kNotFinite);
  EXPECT_EQ(parse_number_text("1e-999", v), NumberText::kNotFinite);
  EXPECT_EQ(parse_number_text("fcs/x", v), NumberText::kNotANumber);
}

TEST(Units, TripletsWithFallbackAxes) {
  LoadReport report;
  XmlDocument doc = parse(R"(<r><loc unit="IN"><x>12</x><y>-24</y><z>6</z></loc>
                 <ori unit="DEG"><roll>180</roll><yaw>90</yaw></ori></r>)",
                          report);
  const Vec3 loc = triplet_as(doc.root().child("loc"), "FT", doc, report);
  EXPECT_DOUBLE_EQ(loc.x, 1.0);
  EXPECT_DOUBLE_EQ(loc.y, -2.0);
  EXPECT_DOUBLE_EQ(loc.z, 0.5);
  const Vec3 ori = triplet_as(doc.root().child("ori"), "RAD", doc, report);
  EXPECT_DOUBLE_EQ(ori.x, std::numbers::pi);
  EXPECT_EQ(ori.y, 0.0);
  EXPECT_DOUBLE_EQ(ori.z, std::numbers::pi / 2);
  EXPECT_FALSE(report.has_errors()) << report.format();
}

TEST(Units, ConvertUnitsFunction) {
  EXPECT_EQ(convert_units(3.0, "", "FT"), 3.0);
  EXPECT_DOUBLE_EQ(*convert_units(1.0, "LBS", "KG"), 0.45359237);
  EXPECT_FALSE(convert_units(1.0, "LBS", "FT").has_value());
  EXPECT_FALSE(convert_units(1.0, "BOGUS", "BOGUS").has_value());
  EXPECT_TRUE(is_known_unit("FT/SEC"));
  EXPECT_FALSE(is_known_unit("FT/FORTNIGHT"));
}

TEST(LoadReport, FormatsOneLinePerDiagnostic) {
  LoadReport r;
  r.error("a.xml:3: <b>", "bad");
  r.warning("a.xml:4: <c>", "odd");
  EXPECT_EQ(r.format(), "a.xml:3: <b>: error: bad\na.xml:4: <c>: warning: odd\n");
  EXPECT_EQ(r.error_count(), 1U);
  EXPECT_EQ(r.warning_count(), 1U);
}

}  // namespace
}  // namespace aerie::fdm
