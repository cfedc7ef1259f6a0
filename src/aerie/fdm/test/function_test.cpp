#include "aerie/fdm/function.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "test_data.hpp"

namespace aerie::fdm {
namespace {

struct Compiled {
  LoadReport report;
  PropertyCatalog catalog;
  XmlDocument doc;
  Function f;
  std::vector<double> props;
  explicit Compiled(const std::string& xml) {
    doc = XmlDocument::load_string(xml, "f.xml", report);
    f = Function::compile(doc.root(), doc, catalog, report);
    props = catalog.initial_values();
  }
  double& p(const char* name) {
    const PropertyId id = catalog.intern(name);
    if (id >= props.size()) props.resize(id + 1, 0.0);
    return props[id];
  }
  double eval() { return f.eval(props.data()); }
};

double eval_expr(const std::string& body) {
  Compiled c("<function>" + body + "</function>");
  EXPECT_FALSE(c.report.has_errors()) << c.report.format();
  return c.eval();
}

TEST(Function, Arithmetic) {
  EXPECT_EQ(eval_expr("<sum><v>1</v><v>2</v><v>3.5</v></sum>"), 6.5);
  EXPECT_EQ(eval_expr("<product><v>2</v><v>3</v><v>-4</v></product>"), -24.0);
  EXPECT_EQ(eval_expr("<difference><v>10</v><v>3</v><v>2</v></difference>"), 5.0);
  EXPECT_EQ(eval_expr("<quotient><v>1</v><v>4</v></quotient>"), 0.25);
  EXPECT_EQ(eval_expr("<quotient><v>1</v><v>0</v></quotient>"), HUGE_VAL);  // JSBSim's choice
  EXPECT_EQ(eval_expr("<pow><v>2</v><v>10</v></pow>"), 1024.0);
  EXPECT_EQ(eval_expr("<avg><v>1</v><v>2</v><v>6</v></avg>"), 3.0);
  EXPECT_EQ(eval_expr("<min><v>3</v><v>-1</v><v>2</v></min>"), -1.0);
  EXPECT_EQ(eval_expr("<max><v>3</v><v>-1</v><v>7</v></max>"), 7.0);
  EXPECT_EQ(eval_expr("<mod><v>7.9</v><v>3</v></mod>"), 1.0);
  EXPECT_DOUBLE_EQ(eval_expr("<fmod><v>7.5</v><v>2</v></fmod>"), 1.5);
  EXPECT_DOUBLE_EQ(eval_expr("<fraction><v>-2.25</v></fraction>"), -0.25);
  EXPECT_EQ(eval_expr("<integer><v>-2.75</v></integer>"), -2.0);
  EXPECT_EQ(eval_expr("<floor><v>-2.5</v></floor>"), -3.0);
  EXPECT_EQ(eval_expr("<ceil><v>2.1</v></ceil>"), 3.0);
  EXPECT_EQ(eval_expr("<abs><v>-3</v></abs>"), 3.0);
  EXPECT_EQ(eval_expr("<sign><v>0</v></sign>"), 1.0);
  EXPECT_EQ(eval_expr("<sign><v>-0.1</v></sign>"), -1.0);
  EXPECT_EQ(eval_expr("<sqrt><v>9</v></sqrt>"), 3.0);
}

TEST(Function, TranscendentalsAndLogs) {
  EXPECT_DOUBLE_EQ(eval_expr("<sin><pi/></sin>") + 1.0, 1.0);
  EXPECT_DOUBLE_EQ(eval_expr("<cos><v>0</v></cos>"), 1.0);
  EXPECT_DOUBLE_EQ(eval_expr("<tan><v>0.5</v></tan>"), std::tan(0.5));
  EXPECT_DOUBLE_EQ(eval_expr("<asin><v>1</v></asin>"), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(eval_expr("<acos><v>0</v></acos>"), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(eval_expr("<atan><v>1</v></atan>"), std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(eval_expr("<atan2><v>1</v><v>-1</v></atan2>"), 3 * std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(eval_expr("<exp><v>1</v></exp>"), std::numbers::e);
  EXPECT_DOUBLE_EQ(eval_expr("<ln><v>1</v></ln>"), 0.0);
  EXPECT_EQ(eval_expr("<ln><v>0</v></ln>"), -HUGE_VAL);
  EXPECT_DOUBLE_EQ(eval_expr("<log10><v>1000</v></log10>"), 3.0);
  EXPECT_DOUBLE_EQ(eval_expr("<log2><v>8</v></log2>"), 3.0);
  EXPECT_DOUBLE_EQ(eval_expr("<toradians><v>180</v></toradians>"), std::numbers::pi);
  EXPECT_DOUBLE_EQ(eval_expr("<todegrees><pi/></todegrees>"), 180.0);
}

TEST(Function, ComparisonsAndLogic) {
  EXPECT_EQ(eval_expr("<lt><v>1</v><v>2</v></lt>"), 1.0);
  EXPECT_EQ(eval_expr("<le><v>2</v><v>2</v></le>"), 1.0);
  EXPECT_EQ(eval_expr("<gt><v>1</v><v>2</v></gt>"), 0.0);
  EXPECT_EQ(eval_expr("<ge><v>1</v><v>2</v></ge>"), 0.0);
  EXPECT_EQ(eval_expr("<eq><v>2</v><v>2</v></eq>"), 1.0);
  EXPECT_EQ(eval_expr("<nq><v>2</v><v>2</v></nq>"), 0.0);
  EXPECT_EQ(eval_expr("<and><v>1</v><v>1</v><v>0</v></and>"), 0.0);
  EXPECT_EQ(eval_expr("<and><v>1</v><v>1</v></and>"), 1.0);
  EXPECT_EQ(eval_expr("<or><v>0</v><v>0</v></or>"), 0.0);
  EXPECT_EQ(eval_expr("<or><v>0</v><v>1</v></or>"), 1.0);
  EXPECT_EQ(eval_expr("<not><v>0</v></not>"), 1.0);
  EXPECT_EQ(eval_expr("<not><v>1</v></not>"), 0.0);
}

TEST(Function, IfThenAndSwitchChooseByProperty) {
  Compiled c(R"(<function><ifthen>
      <gt><p>x</p><v>0</v></gt>
      <product><p>x</p><v>10</v></product>
      <p>-y</p>
    </ifthen></function>)");
  ASSERT_FALSE(c.report.has_errors()) << c.report.format();
  c.p("x") = 2.0;
  c.p("y") = 5.0;
  EXPECT_EQ(c.eval(), 20.0);
  c.p("x") = -1.0;
  EXPECT_EQ(c.eval(), -5.0);

  Compiled s("<function><switch><p>i</p><v>10</v><v>20</v><p>z</p></switch></function>");
  ASSERT_FALSE(s.report.has_errors()) << s.report.format();
  s.p("z") = 33.0;
  s.p("i") = 0.0;
  EXPECT_EQ(s.eval(), 10.0);
  s.p("i") = 1.4;  // rounds to 1
  EXPECT_EQ(s.eval(), 20.0);
  s.p("i") = 1.6;
  EXPECT_EQ(s.eval(), 33.0);
  s.p("i") = 99.0;  // JSBSim stops here; aerie clamps to the last value
  EXPECT_EQ(s.eval(), 33.0);
  s.p("i") = -3.0;
  EXPECT_EQ(s.eval(), 10.0);
}

TEST(Function, Interpolate1dMatchesJsbsimBisection) {
  Compiled c(R"(<function><interpolate1d><p>x</p>
      <v>0</v><v>0</v>  <v>1</v><v>10</v>  <v>3</v><v>30</v>  <v>4</v><v>0</v>
    </interpolate1d></function>)");
  ASSERT_FALSE(c.report.has_errors()) << c.report.format();
  const std::pair<double, double> cases[] = {{-1, 0}, {0, 0},    {0.5, 5}, {1, 10}, {2, 20},
                                             {3, 30}, {3.5, 15}, {4, 0},   {9, 0}};
  for (auto [x, y] : cases) {
    c.p("x") = x;
    EXPECT_DOUBLE_EQ(c.eval(), y) << "x=" << x;
  }
}

TEST(Function, PropertiesNegateAndNamedFunctionsStore) {
  Compiled c(R"(<function name="aero/coefficient/X">
      <description>ignored</description>
      <product><property>aero/qbar-psf</property><property>-aero/alpha-rad</property>
               <value>2</value></product></function>)");
  ASSERT_FALSE(c.report.has_errors()) << c.report.format();
  ASSERT_TRUE(c.f.output().has_value());
  EXPECT_EQ(c.catalog.name(*c.f.output()), "aero/coefficient/X");
  c.p("aero/qbar-psf") = 3.0;
  c.p("aero/alpha-rad") = 0.5;
  EXPECT_EQ(c.eval(), -3.0);
  EXPECT_EQ(c.props[*c.f.output()], 0.0);  // eval() does not store
  EXPECT_EQ(c.f.eval_and_store(c.props.data()), -3.0);
  EXPECT_EQ(c.props[*c.f.output()], -3.0);
  const std::vector<PropertyId> in = c.f.inputs();
  EXPECT_EQ(in.size(), 2U);
}

TEST(Function, ConstantSubtreesAreFolded) {
  Compiled c(R"(<function><product><p>x</p>
      <sum><v>1</v><v>2</v></sum><quotient><v>1</v><v>4</v></quotient></product></function>)");
  ASSERT_FALSE(c.report.has_errors());
  // p(x), then "times 3" and "times 0.25" fused into one instruction each.
  EXPECT_EQ(c.f.program_size(), 3U);
  c.p("x") = 8.0;
  EXPECT_EQ(c.eval(), 6.0);
  EXPECT_FALSE(c.f.is_constant());
  Compiled k("<function><sum><v>1</v><pow><v>2</v><v>3</v></pow></sum></function>");
  EXPECT_TRUE(k.f.is_constant());
  EXPECT_EQ(k.f.program_size(), 1U);
  EXPECT_EQ(k.eval(), 9.0);
}

TEST(Function, PropertyProductRunsAreOneInstructionAndKeepJumps) {
  // p(a) * p(b) * p(c) * 0.5 is fused to one "push a*b*c*0.5"; a negated factor ends a run.
  Compiled c(R"(<function><product><p>a</p><p>b</p><p>c</p><v>0.5</v></product></function>)");
  ASSERT_FALSE(c.report.has_errors());
  EXPECT_EQ(c.f.program_size(), 1U);
  c.p("a") = 3.0;
  c.p("b") = -2.0;
  c.p("c") = 5.0;
  EXPECT_EQ(c.eval(), -15.0);
  EXPECT_EQ(c.f.inputs().size(), 3U);
  EXPECT_FALSE(c.f.is_constant());
  // Runs inside both branches of an ifthen, and after it: the jumps must still land right.
  Compiled j(R"(<function><product><ifthen><p>k</p>
      <product><p>a</p><p>b</p><p>-c</p><p>b</p></product>
      <product><p>c</p><p>c</p></product></ifthen><p>a</p><p>a</p></product></function>)");
  ASSERT_FALSE(j.report.has_errors()) << j.report.format();
  j.p("a") = 3.0;
  j.p("b") = -2.0;
  j.p("c") = 5.0;
  j.p("k") = 1.0;
  EXPECT_EQ(j.eval(), 3.0 * -2.0 * -5.0 * -2.0 * 3.0 * 3.0);
  j.p("k") = 0.0;
  EXPECT_EQ(j.eval(), 5.0 * 5.0 * 3.0 * 3.0);
}

TEST(Function, ConcatenatedFunctionsStoreEachOutputAndSum) {
  // Functions sharing one catalog: a product with a table, an ifthen (jumps) whose branches
  // hold product runs, a lone product run with a constant (one fused instruction in the list)
  // and one that reads the others' outputs. Concatenated, they
  // must give the same outputs and the sum of a loop of eval_and_store.
  LoadReport report;
  PropertyCatalog catalog;
  const XmlDocument doc = XmlDocument::load_string(R"(<fs>
      <function name="out/a"><product><p>q</p><p>s</p><table><independentVar>x</independentVar>
        <tableData>
          0 1
          1 3
        </tableData></table><v>0.5</v></product></function>
      <function name="out/b"><ifthen><p>k</p><product><p>q</p><p>s</p></product>
        <product><p>s</p><p>s</p><v>4</v></product></ifthen></function>
      <function name="out/c"><product><p>q</p><p>s</p><v>0.5</v></product></function>
      <function><sum><p>out/a</p><p>out/c</p><p>x</p></sum></function></fs>)",
                                                   "f.xml", report);
  std::vector<Function> fs;
  for (pugi::xml_node n : doc.root().children("function")) {
    fs.push_back(Function::compile(n, doc, catalog, report));
  }
  ASSERT_FALSE(report.has_errors()) << report.format();
  const Function list = Function::concatenate(fs);
  EXPECT_FALSE(list.output().has_value());
  for (const double k : {0.0, 1.0}) {
    std::vector<double> one = catalog.initial_values();
    one[*catalog.find("q")] = 3.0;
    one[*catalog.find("s")] = 1.5;
    one[*catalog.find("x")] = 0.25;
    one[*catalog.find("k")] = k;
    std::vector<double> all = one;
    double sum = 0.0;
    for (const Function& f : fs) sum += f.eval_and_store(one.data());
    EXPECT_EQ(list.eval_and_store(all.data()), sum);
    EXPECT_EQ(all, one);
    EXPECT_EQ(all[*catalog.find("out/a")], 3.0 * 1.5 * 1.5 * 0.5);
    EXPECT_EQ(all[*catalog.find("out/b")], k != 0.0 ? 4.5 : 9.0);
    EXPECT_EQ(all[*catalog.find("out/c")], 2.25);
  }
  EXPECT_EQ(Function::concatenate({}).eval_and_store(nullptr), 0.0);
}

TEST(Function, TablesInsideFunctions) {
  Compiled c(R"(<function><product><p>q</p><table>
      <independentVar>aero/alpha-rad</independentVar>
      <tableData>
        -1  -2
         1   2
      </tableData></table></product></function>)");
  ASSERT_FALSE(c.report.has_errors()) << c.report.format();
  c.p("q") = 10.0;
  c.p("aero/alpha-rad") = 0.25;
  EXPECT_EQ(c.eval(), 5.0);
}

TEST(Function, PrefixReplacesHashAndPrefixesNames) {
  LoadReport report;
  PropertyCatalog catalog;
  XmlDocument doc = XmlDocument::load_string(
      "<function name=\"propulsion/engine[#]/x\"><p>fcs/throttle-cmd-norm[#]</p></function>",
      "e.xml", report);
  Function f = Function::compile(doc.root(), doc, catalog, report, "1");
  ASSERT_FALSE(report.has_errors()) << report.format();
  EXPECT_EQ(catalog.name(*f.output()), "propulsion/engine[1]/x");
  EXPECT_TRUE(catalog.find("fcs/throttle-cmd-norm[1]").has_value());
  Function g = Function::compile(doc.root(), doc, catalog, report, "0");
  EXPECT_EQ(catalog.name(*g.output()), "propulsion/engine/x");  // [0] is the default index
}

TEST(Function, ErrorsNameFileLineAndElement) {
  Compiled a("<function>\n<sum><v>1</v>\n<bogus/></sum></function>");
  EXPECT_TRUE(a.report.has_errors());
  EXPECT_TRUE(a.report.mentions("f.xml:3: <bogus>")) << a.report.format();
  EXPECT_TRUE(a.report.mentions("unknown function element <bogus>"));
  EXPECT_EQ(a.eval(), 0.0);  // a broken sub-tree evaluates to 0

  Compiled b("<function><pow><v>1</v></pow></function>");
  EXPECT_TRUE(b.report.mentions("<pow> takes exactly 2 argument(s), found 1"));
  Compiled c("<function><v>1</v><v>2</v></function>");
  EXPECT_TRUE(c.report.mentions("exactly one expression element, found 2"));
  Compiled d("<function><ifthen><v>1</v><v>2</v></ifthen></function>");
  EXPECT_TRUE(d.report.mentions("<ifthen> takes exactly 3"));
  Compiled e("<function><value>abc</value></function>");
  EXPECT_TRUE(e.report.mentions("expected a number"));
  Compiled g("<function><sum><v>4</v></sum></function>");
  EXPECT_FALSE(g.report.has_errors());
  EXPECT_EQ(g.report.warning_count(), 1U);
  EXPECT_EQ(g.eval(), 4.0);
  Compiled h("<function><urandom lower=\"2\" upper=\"4\"/></function>");
  EXPECT_TRUE(h.report.mentions("not random"));
  EXPECT_EQ(h.eval(), 3.0);
  Compiled i("<function>\n<random mean=\"nan\"/></function>");
  EXPECT_TRUE(i.report.mentions("f.xml:2: <random>")) << i.report.format();
  EXPECT_TRUE(i.report.mentions("mean=\"nan\" is not a finite number"));
  EXPECT_EQ(i.eval(), 0.0);
  Compiled k("<function><v>inf</v></function>");
  EXPECT_TRUE(k.report.mentions("expected a finite number, but got \"inf\""));
}

TEST(Function, DeepNestingIsRejectedNotCrashing) {
  std::string xml = "<function>";
  for (int i = 0; i < 300; ++i) xml += "<abs>";
  xml += "<v>1</v>";
  for (int i = 0; i < 300; ++i) xml += "</abs>";
  xml += "</function>";
  Compiled c(xml);
  EXPECT_TRUE(c.report.mentions("nesting deeper"));
  EXPECT_EQ(c.eval(), 0.0);
  // A wide sum needs no deep stack: values are folded as they come.
  std::string wide = "<function><sum>";
  for (int i = 0; i < 500; ++i) wide += "<p>x</p>";
  wide += "</sum></function>";
  Compiled w(wide);
  EXPECT_FALSE(w.report.has_errors());
  w.p("x") = 0.5;
  EXPECT_EQ(w.eval(), 250.0);
  EXPECT_LE(w.f.stack_depth(), 2);
}

// ---- Every function of the Rascal model against a plain tree-walking evaluation -------------

// The reference: evaluates the XML directly, as FGFunction does, with FGTable's formulas written
// the simplest way (linear scan, explicit clamping).
class Reference {
 public:
  Reference(const PropertyCatalog& c, const std::vector<double>& p) : catalog_(c), props_(p) {}

  double eval(pugi::xml_node n) const {
    const std::string name = n.name();
    std::vector<double> a;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element || std::string(c.name()) == "description") continue;
      if (name == "table" || name == "function" || name == "property" || name == "value") break;
      a.push_back(eval(c));
    }
    if (name == "function") return eval(child(n));
    if (name == "value") return std::stod(n.child_value());
    if (name == "property") return prop(n.child_value());
    if (name == "product") {
      double r = 1.0;
      for (double v : a) r *= v;
      return r;
    }
    if (name == "sum") {
      double r = 0.0;
      for (double v : a) r += v;
      return r;
    }
    if (name == "difference") {
      double r = a[0];
      for (std::size_t i = 1; i < a.size(); ++i) r -= a[i];
      return r;
    }
    if (name == "quotient") return a[1] != 0.0 ? a[0] / a[1] : HUGE_VAL;
    if (name == "pow") return std::pow(a[0], a[1]);
    if (name == "abs") return std::fabs(a[0]);
    if (name == "table") return table(n);
    ADD_FAILURE() << "reference evaluator lacks <" << name << ">";
    return 0.0;
  }

 private:
  static pugi::xml_node child(pugi::xml_node n) {
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (c.type() == pugi::node_element && std::string(c.name()) != "description") return c;
    }
    return {};
  }

  double prop(std::string s) const {
    s.erase(0, s.find_first_not_of(" \t\n"));
    s.erase(s.find_last_not_of(" \t\n") + 1);
    double sign = 1.0;
    if (s[0] == '-') {
      sign = -1.0;
      s.erase(0, 1);
    }
    return sign * props_[*catalog_.find(s)];
  }

  static std::vector<std::vector<double>> rows(pugi::xml_node data) {
    std::string text;
    for (pugi::xml_node t = data.first_child(); t; t = t.next_sibling()) {
      if (t.type() == pugi::node_pcdata) text += t.value();
    }
    std::vector<std::vector<double>> out;
    std::size_t pos = 0;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      std::istringstream line(text.substr(pos, end - pos));
      std::vector<double> r;
      double v = 0.0;
      while (line >> v) r.push_back(v);
      if (!r.empty()) out.push_back(r);
      pos = end + 1;
    }
    return out;
  }

  static double interp(double x, double x0, double x1, double y0, double y1) {
    const double f = std::clamp((x - x0) / (x1 - x0), 0.0, 1.0);
    return f * (y1 - y0) + y0;
  }

  double table(pugi::xml_node t) const {
    std::vector<double> keys;
    for (pugi::xml_node iv = t.child("independentVar"); iv;
         iv = iv.next_sibling("independentVar")) {
      keys.push_back(prop(iv.child_value()));
    }
    const auto r = rows(t.child("tableData"));
    if (keys.size() == 1) {
      const double k = keys[0];
      if (k <= r.front()[0]) return r.front()[1];
      if (k >= r.back()[0]) return r.back()[1];
      for (std::size_t i = 1; i < r.size(); ++i) {
        if (k <= r[i][0]) return interp(k, r[i - 1][0], r[i][0], r[i - 1][1], r[i][1]);
      }
    }
    ADD_FAILURE() << "reference evaluator handles 1-D tables only";
    return 0.0;
  }

  const PropertyCatalog& catalog_;
  const std::vector<double>& props_;
};

TEST(Function, EveryRascalFunctionMatchesAReferenceEvaluation) {
  LoadReport report;
  PropertyCatalog catalog;
  XmlDocument doc = XmlDocument::load_file(testing::reference_model_path(), report);
  ASSERT_TRUE(doc.ok()) << report.format();
  std::vector<std::pair<pugi::xml_node, Function>> functions;
  for (pugi::xpath_node x : doc.root().select_nodes("//function")) {
    functions.emplace_back(x.node(), Function::compile(x.node(), doc, catalog, report));
  }
  ASSERT_EQ(functions.size(), 21U);
  ASSERT_FALSE(report.has_errors()) << report.format();
  std::vector<double> props = catalog.initial_values();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> alpha(-2.0, 2.0);  // past both ends of the tables
  std::uniform_real_distribution<double> any(-50.0, 50.0);
  const Reference ref(catalog, props);
  for (int trial = 0; trial < 2000; ++trial) {
    for (std::size_t i = 0; i < props.size(); ++i) {
      const std::string& n = catalog.name(static_cast<PropertyId>(i));
      props[i] = (n.find("-rad") != std::string::npos || n.find("mach") != std::string::npos)
                     ? alpha(rng)
                     : any(rng);
    }
    for (const auto& [node, f] : functions) {
      const double expected = ref.eval(node);
      const double got = f.eval(props.data());
      ASSERT_DOUBLE_EQ(got, expected) << doc.where(node) << " " << node.attribute("name").value();
    }
  }
}

}  // namespace
}  // namespace aerie::fdm
