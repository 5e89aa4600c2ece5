#include <sstream>

#include <gtest/gtest.h>

#include "ptdoe/sim/schema.hpp"

namespace ptdoe::sim {
namespace {

Field example_schema() {
  return object_field("scene", {
      quantity_field("height", Dimension::Length, "mm", "powder height").above(0.0).def(0.01),
      real_field("friction", "wall friction").at_least(0.0).below(1.0).def(0.15),
      integer_field("slices", "intervals").at_least(2).def(100.0),
      choice_field("method", {"auto", "closed_form"}, "method").def(std::string("auto")),
      boolean_field("drag", "air drag").def(0.0),
      object_field("material", {real_field("poisson", "Poisson ratio").at_least(0.0).below(0.5).def(0.3)}, "material"),
  }, "test scene");
}

Diagnostics check(const std::string& yaml) {
  Diagnostics d;
  check_object(example_schema(), YAML::Load(yaml), "scene", d);
  return d;
}

TEST(Schema, AcceptsAValidDocument) {
  EXPECT_TRUE(check("height: 12 mm\nfriction: 0.2\nslices: 1e3\nmethod: auto\ndrag: true\nmaterial: {poisson: 0.25}\n").empty());
}

TEST(Schema, UnknownKeySuggestsTheNearestAndGivesTheLine) {
  const Diagnostics d = check("height: 1 mm\nfriciton: 0.2\n");
  ASSERT_EQ(d.items().size(), 1u);
  EXPECT_EQ(d.items()[0].mark.line, 2);
  EXPECT_EQ(d.items()[0].path, "scene.friciton");
  EXPECT_NE(d.items()[0].message.find("did you mean 'friction'"), std::string::npos) << d.items()[0].message;
}

// A model's parameter belongs to its model: given at other than its default while the sibling
// choice names another model, it is an error at its line (a resolved plan writes every default,
// which is no mistake); with its model chosen, or by default, it is accepted.
TEST(Schema, AModelsParameterGivenForAnotherModelIsAnError) {
  const Field contact = object_field("contact", {
      choice_field("cohesion", {"none", "jkr"}, "model").def(std::string("none")),
      real_field("gamma", "JKR's work of adhesion").at_least(0.0).def(0.0).only_with("cohesion", {"jkr"}),
  }, "contact");
  auto diagnose = [&](const std::string& yaml) {
    Diagnostics d;
    check_object(contact, YAML::Load(yaml), "contact", d);
    return d;
  };
  EXPECT_TRUE(diagnose("cohesion: jkr\ngamma: 0.2\n").empty());
  EXPECT_TRUE(diagnose("gamma: 0\n").empty());
  const Diagnostics d = diagnose("cohesion: none\ngamma: 0.2\n");
  ASSERT_EQ(d.items().size(), 1u);
  EXPECT_EQ(d.items()[0].mark.line, 2);
  EXPECT_NE(d.format("f").find("contact.gamma: 'gamma' belongs to cohesion: jkr, but cohesion is 'none' here"), std::string::npos)
      << d.format("f");
  EXPECT_NE(diagnose("gamma: 0.2\n").format("f").find("(its default)"), std::string::npos);
}

TEST(Schema, WrongTypesAndRangesAreReported) {
  const Diagnostics d = check("height: -2 mm\nfriction: high\nslices: 2.5\nmethod: fast\ndrag: maybe\n");
  ASSERT_EQ(d.items().size(), 5u);
  EXPECT_NE(d.items()[0].message.find("impossible"), std::string::npos);
  EXPECT_NE(d.items()[0].message.find("-2 mm"), std::string::npos) << d.items()[0].message;
  EXPECT_NE(d.items()[1].message.find("expected number"), std::string::npos);
  EXPECT_NE(d.items()[2].message.find("integer"), std::string::npos);
  EXPECT_NE(d.items()[3].message.find("not one of"), std::string::npos);
  EXPECT_NE(d.items()[4].message.find("true or false"), std::string::npos);
}

TEST(Schema, QuantitiesTakeUnitsOfTheirDimensionOnly) {
  Field height = example_schema().fields[0];
  EXPECT_DOUBLE_EQ(*read_number(height, YAML::Load("12 mm")).value, 0.012);
  EXPECT_DOUBLE_EQ(*read_number(height, YAML::Load("0.5")).value, 0.5);  // a plain number is SI
  const auto wrong = read_number(height, YAML::Load("5 Hz"));
  EXPECT_FALSE(wrong.value);
  EXPECT_NE(wrong.error.find("frequency"), std::string::npos) << wrong.error;
  const auto unknown = read_number(height, YAML::Load("5 mmm"));
  EXPECT_NE(unknown.error.find("unknown unit 'mmm'"), std::string::npos) << unknown.error;
}

TEST(Schema, DuplicateKeysAreErrors) {
  const Diagnostics d = check("friction: 0.1\nfriction: 0.2\n");
  ASSERT_EQ(d.items().size(), 1u);
  EXPECT_NE(d.items()[0].message.find("duplicate"), std::string::npos);
}

TEST(Schema, ResolveFillsDefaultsAndFlattensObjects) {
  const ParameterSet p = resolve_parameters(example_schema(), YAML::Load("height: 2 mm\nmaterial: {poisson: 0.2}\n"));
  EXPECT_DOUBLE_EQ(p.number("height"), 0.002);
  EXPECT_DOUBLE_EQ(p.number("friction"), 0.15);
  EXPECT_EQ(p.integer("slices"), 100);
  EXPECT_EQ(p.text("method"), "auto");
  EXPECT_FALSE(p.flag("drag"));
  EXPECT_DOUBLE_EQ(p.number("material.poisson"), 0.2);
  EXPECT_THROW(p.number("nothing"), std::out_of_range);
}

TEST(Schema, PrintsEveryKeyWithDefaultTypeAndDoc) {
  std::ostringstream out;
  print_schema(out, example_schema());
  const std::string text = out.str();
  EXPECT_NE(text.find("height: 10 mm"), std::string::npos) << text;
  EXPECT_NE(text.find("friction: 0.15"), std::string::npos);
  EXPECT_NE(text.find(">= 0, < 1"), std::string::npos);
  EXPECT_NE(text.find("material:"), std::string::npos);
  EXPECT_NE(text.find("  poisson: 0.3"), std::string::npos);
}

TEST(Schema, NearestNameOnlySuggestsLikelyTypos) {
  EXPECT_EQ(nearest_name("simulater", {"simulator", "seed"}), "simulator");
  EXPECT_EQ(nearest_name("levles", {"levels", "unit"}), "levels");
  EXPECT_FALSE(nearest_name("colour", {"seed", "array"}).has_value());
}

}  // namespace
}  // namespace ptdoe::sim
