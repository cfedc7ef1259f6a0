#include "aerie/fdm/property.hpp"

#include <gtest/gtest.h>

#include "aerie/fdm/xml.hpp"

namespace aerie::fdm {
namespace {

TEST(PropertyCatalog, NormalizesJsbsimSpellings) {
  EXPECT_EQ(PropertyCatalog::normalize("  /fdm/jsbsim/aero/qbar-psf "), "aero/qbar-psf");
  EXPECT_EQ(PropertyCatalog::normalize("propulsion/engine[0]/thrust-lbs"),
            "propulsion/engine/thrust-lbs");
  EXPECT_EQ(PropertyCatalog::normalize("propulsion/engine[1]/thrust-lbs"),
            "propulsion/engine[1]/thrust-lbs");
}

TEST(PropertyCatalog, MakePropertyNameAsJsbsim) {
  EXPECT_EQ(PropertyCatalog::make_property_name("Pitch Trim Sum", true), "pitch-trim-sum");
  EXPECT_EQ(PropertyCatalog::make_property_name("aero/My Coef", false), "aero/My-Coef");
  EXPECT_TRUE(is_index_prefix("12"));
  EXPECT_FALSE(is_index_prefix(""));
  EXPECT_FALSE(is_index_prefix("1a"));
}

TEST(PropertyCatalog, PropertyReferencesWithSignAndIndex) {
  PropertyCatalog c;
  LoadReport report;
  const PropertyRef a =
      parse_property_ref("  -fcs/throttle-cmd-norm[#] ", "2", c, "e.xml:1", report);
  EXPECT_EQ(a.sign, -1.0);
  EXPECT_EQ(c.name(a.id), "fcs/throttle-cmd-norm[2]");
  const PropertyRef b = parse_property_ref("x[#]", "", c, "e.xml:2", report);
  EXPECT_EQ(report.error_count(), 1U);
  EXPECT_TRUE(report.mentions("illegal use of '#'"));
  EXPECT_EQ(b.sign, 1.0);
  (void)parse_property_ref("  ", "", c, "e.xml:3", report);
  EXPECT_TRUE(report.mentions("empty property name"));
  EXPECT_EQ(report.diagnostics().back().where, "e.xml:3");
}

TEST(PropertyCatalog, InternFindsExistingSlots) {
  PropertyCatalog c;
  PropertyId a = c.intern("aero/alpha-rad");
  PropertyId b = c.intern("/aero/alpha-rad");
  EXPECT_EQ(a, b);
  EXPECT_EQ(c.size(), 1U);
  EXPECT_EQ(c.find("fdm/jsbsim/aero/alpha-rad"), a);
  EXPECT_FALSE(c.find("aero/beta-rad").has_value());
  EXPECT_EQ(c.name(a), "aero/alpha-rad");
}

TEST(PropertyCatalog, InitialValuesAndHiddenSlots) {
  PropertyCatalog c;
  PropertyId a = c.intern("fcs/x");
  PropertyId h = c.add_hidden("fcs/lag");
  c.set_initial(a, 2.5);
  c.set_initial(h, -1.0);
  EXPECT_TRUE(c.is_hidden(h));
  EXPECT_FALSE(c.is_hidden(a));
  EXPECT_FALSE(c.find(c.name(h)).has_value());
  std::vector<double> v = c.initial_values();
  ASSERT_EQ(v.size(), 2U);
  EXPECT_EQ(v[a], 2.5);
  EXPECT_EQ(v[h], -1.0);
}

TEST(PropertyCatalog, WarnsAboutReadButNeverWritten) {
  PropertyCatalog c;
  PropertyId r = c.intern("fcs/read-only");
  PropertyId w = c.intern("fcs/written");
  PropertyId d = c.intern("fcs/declared");
  c.note_read(r, "a.xml:3: <input>");
  c.note_read(w, "a.xml:4: <input>");
  c.note_written(w, "engine");
  c.note_read(d, "a.xml:5: <input>");
  c.set_initial(d, 1.0);
  LoadReport report;
  c.report_unwritten(report);
  EXPECT_EQ(report.warning_count(), 1U);
  EXPECT_FALSE(report.has_errors());
  ASSERT_EQ(report.diagnostics().size(), 1U);
  EXPECT_NE(report.diagnostics()[0].message.find("fcs/read-only is read at a.xml:3"),
            std::string::npos);
}

}  // namespace
}  // namespace aerie::fdm
