#include "aerie/fdm/table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace aerie::fdm {
namespace {

struct Fixture {
  LoadReport report;
  PropertyCatalog catalog;
  XmlDocument doc;
  std::optional<Table> table;
  explicit Fixture(const std::string& xml) {
    doc = XmlDocument::load_string(xml, "t.xml", report);
    table = Table::compile(doc.root(), doc, catalog, report);
  }
};

TEST(Table, OneDimensionInterpolatesAndClamps) {
  Fixture f(R"(<table><independentVar>aero/alpha-rad</independentVar><tableData>
      -1.0  10
       0.0  20
       2.0  40
    </tableData></table>)");
  ASSERT_TRUE(f.table) << f.report.format();
  const Table& t = *f.table;
  EXPECT_EQ(t.dimensions(), 1);
  EXPECT_EQ(t.rows(), 3U);
  EXPECT_EQ(t.lookup(-5.0), 10.0);  // clamped below
  EXPECT_EQ(t.lookup(-1.0), 10.0);
  EXPECT_EQ(t.lookup(-0.5), 15.0);
  EXPECT_EQ(t.lookup(0.0), 20.0);
  EXPECT_EQ(t.lookup(0.5), 25.0);
  EXPECT_EQ(t.lookup(2.0), 40.0);
  EXPECT_EQ(t.lookup(9.0), 40.0);  // clamped above, never extrapolated
  std::vector<double> props = f.catalog.initial_values();
  props[*f.catalog.find("aero/alpha-rad")] = 1.0;
  EXPECT_EQ(t.eval(props.data()), 30.0);
  EXPECT_EQ(t.min_value(), 10.0);
  EXPECT_EQ(t.max_value(), 40.0);
}

TEST(Table, TwoDimensionsBilinearWithClampedFactors) {
  Fixture f(R"(<table>
      <independentVar lookup="row">r</independentVar>
      <independentVar lookup="column">-c</independentVar>
      <tableData>
              0    10
        0     1     3
        1     5    11
      </tableData></table>)");
  ASSERT_TRUE(f.table) << f.report.format();
  const Table& t = *f.table;
  EXPECT_EQ(t.dimensions(), 2);
  EXPECT_EQ(t.columns(), 2U);
  EXPECT_EQ(t.lookup(0.0, 0.0), 1.0);
  EXPECT_EQ(t.lookup(1.0, 10.0), 11.0);
  // Row 0.5, column 5: col1 = 0.5*5 + 0.5*1 = 3, col2 = 0.5*11 + 0.5*3 = 7, value 5.
  EXPECT_EQ(t.lookup(0.5, 5.0), 5.0);
  EXPECT_EQ(t.lookup(-3.0, 20.0), 3.0);  // both clamped
  EXPECT_EQ(t.lookup(0.25, -1.0), 0.75 * 1 + 0.25 * 5);
  std::vector<double> props = f.catalog.initial_values();
  props[*f.catalog.find("r")] = 1.0;
  props[*f.catalog.find("c")] = -2.5;  // the column key is negated: 2.5
  EXPECT_DOUBLE_EQ(t.eval(props.data()), 5.0 + 0.25 * 6.0);
}

TEST(Table, ThreeDimensionsInterpolateBetweenSlices) {
  Fixture f(R"(<table>
      <independentVar lookup="row">r</independentVar>
      <independentVar lookup="column">c</independentVar>
      <independentVar lookup="table">p</independentVar>
      <tableData breakPoint="0">
            0  1
        0   0  1
        1   2  3
      </tableData>
      <tableData breakPoint="10">
            0  2
        0  10 30
        2  20 40
      </tableData></table>)");
  ASSERT_TRUE(f.table) << f.report.format();
  const Table& t = *f.table;
  EXPECT_EQ(t.dimensions(), 3);
  EXPECT_EQ(t.lookup(1.0, 1.0, -1.0), 3.0);   // first slice
  EXPECT_EQ(t.lookup(2.0, 2.0, 99.0), 40.0);  // last slice
  // Midway: slice 0 at (0.5, 0.5) = 1.5; slice 1 at (0.5, 0.5): col1 = 12.5, col2 = 32.5 -> 17.5.
  EXPECT_DOUBLE_EQ(t.lookup(0.5, 0.5, 5.0), 0.5 * 1.5 + 0.5 * 17.5);
}

TEST(Table, OneColumnTwoDimensionalIsLookedUpAsOneDimensional) {
  Fixture f(R"(<table><independentVar lookup="row">r</independentVar>
      <independentVar lookup="column">c</independentVar><tableData>
          7
      0   1
      2   5
    </tableData></table>)");
  ASSERT_TRUE(f.table) << f.report.format();
  EXPECT_EQ(f.table->lookup(1.0, 100.0), 3.0);
}

TEST(Table, InternalTablesUseExplicitKeys) {
  Fixture f(R"(<table name="C_THRUST" type="internal"><tableData>
      0.0  0.0776
      0.1  0.0744
      1.0 -0.0058
    </tableData></table>)");
  ASSERT_TRUE(f.table) << f.report.format();
  EXPECT_TRUE(f.table->internal());
  EXPECT_FALSE(f.table->output().has_value());
  EXPECT_DOUBLE_EQ(f.table->lookup(0.05), 0.076);
}

TEST(Table, CommentsInsideDataAreSkipped) {
  Fixture f(R"(<table><independentVar>m</independentVar><tableData>
      0.0  -0.5  <!-- was -1.1 -->
      1.0  -0.7
    </tableData></table>)");
  ASSERT_TRUE(f.table) << f.report.format();
  EXPECT_EQ(f.table->rows(), 2U);
  EXPECT_DOUBLE_EQ(f.table->lookup(0.5), -0.6);
}

TEST(Table, RaggedRowIsAnErrorAtItsLine) {
  Fixture f(
      "<table><independentVar lookup=\"row\">r</independentVar>\n"
      "<independentVar lookup=\"column\">c</independentVar><tableData>\n"
      "   0 1 2\n"
      "0  1 2 3\n"
      "1  1 2\n"
      "</tableData></table>");
  EXPECT_FALSE(f.table);
  EXPECT_TRUE(f.report.mentions("t.xml:5: <tableData>")) << f.report.format();
  EXPECT_TRUE(f.report.mentions("needs 4 numbers"));
}

TEST(Table, NonMonotonicBreakpointsAreErrors) {
  Fixture f(
      "<table><independentVar>r</independentVar><tableData>\n"
      "0 1\n"
      "2 2\n"
      "1 3\n"
      "</tableData></table>");
  EXPECT_FALSE(f.table);
  EXPECT_TRUE(f.report.mentions("t.xml:4: <tableData>")) << f.report.format();
  EXPECT_TRUE(f.report.mentions("not monotonically increasing"));
}

TEST(Table, MissingAxesAndBadNumbersAreErrors) {
  Fixture a("<table><tableData>0 1\n1 2</tableData></table>");
  EXPECT_FALSE(a.table);
  EXPECT_TRUE(a.report.mentions("no independentVar"));
  Fixture b("<table><independentVar>r</independentVar><tableData>0 1\n1 x2</tableData></table>");
  EXPECT_FALSE(b.table);
  EXPECT_TRUE(b.report.mentions("bad number \"x2\""));
  Fixture c(
      "<table><independentVar>r</independentVar>\n"
      "<tableData>\n   0 1\n0  1 2\n</tableData></table>");
  EXPECT_FALSE(c.table);  // 2-D data, one axis declared
  EXPECT_TRUE(c.report.mentions("1 lookup axes were declared, but the data is 2-D"));
  Fixture d(
      "<table><independentVar lookup=\"diagonal\">r</independentVar><tableData>0 1"
      "</tableData></table>");
  EXPECT_FALSE(d.table);
  EXPECT_TRUE(d.report.mentions("diagonal"));
  Fixture e("<table><independentVar>r</independentVar></table>");
  EXPECT_FALSE(e.table);
  EXPECT_TRUE(e.report.mentions("no <tableData>"));
}

TEST(Table, NamedTableDefinesItsProperty) {
  Fixture f(
      "<table name=\"aero/my table\"><independentVar>r</independentVar>"
      "<tableData>0 1\n1 2</tableData></table>");
  ASSERT_TRUE(f.table) << f.report.format();
  ASSERT_TRUE(f.table->output().has_value());
  EXPECT_EQ(f.catalog.name(*f.table->output()), "aero/my-table");
}

TEST(Table, NanKeysDoNotCrash) {
  Fixture f(
      "<table><independentVar lookup=\"row\">r</independentVar>"
      "<independentVar lookup=\"column\">c</independentVar><tableData>\n"
      "  0 1\n0 1 2\n1 3 4\n</tableData></table>");
  ASSERT_TRUE(f.table);
  EXPECT_TRUE(std::isnan(f.table->lookup(std::nan(""), 0.5)));
}

}  // namespace
}  // namespace aerie::fdm
