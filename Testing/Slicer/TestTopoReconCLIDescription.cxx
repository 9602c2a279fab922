// The CLI module's --xml, parsed by SlicerExecutionModel's ModuleDescriptionParser as Slicer
// parses it when it discovers the module: every parameter with the tag, type, channel and flag
// Slicer needs to build its panel and pass the node files.
#include <ModuleDescription.h>
#include <ModuleDescriptionParser.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

namespace
{
std::string command_output(const std::string& command)
{
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe)
  {
    return out;
  }
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
  {
    out.append(buffer, n);
  }
  ::pclose(pipe);
  return out;
}
} // namespace

TEST(TopoReconCLIDescription, ParsesWithEveryParameterSlicerNeeds)
{
  const std::string xml = command_output(std::string(TOPORECON_SLICER_CLI) + " --xml");
  ASSERT_FALSE(xml.empty());
  ModuleDescription description;
  ModuleDescriptionParser parser;
  ASSERT_EQ(parser.Parse(xml, description), 0);
  EXPECT_EQ(description.GetTitle(), "TopoRecon Reconstruction");
  EXPECT_EQ(description.GetCategory(), "Surface Models");

  std::map<std::string, ModuleParameter> byName;
  bool advancedGroup = false;
  for (const ModuleParameterGroup& group : description.GetParameterGroups())
  {
    advancedGroup = advancedGroup || group.GetAdvanced() == "true";
    for (const ModuleParameter& p : group.GetParameters())
    {
      byName[p.GetName()] = p;
    }
  }
  EXPECT_TRUE(advancedGroup) << "mesh density, smoothing and beam are advanced";
  struct Expected
  {
    const char* name;
    const char* tag;
    const char* channel;
  };
  for (const Expected& e : { Expected{ "curves", "pointfile", "input" },
         Expected{ "inputVolume", "image", "input" }, Expected{ "genus", "integer", "" },
         Expected{ "beta", "double", "" }, Expected{ "priorBeta", "double", "" },
         Expected{ "curveSmoothing", "double", "" },
         Expected{ "meshDensity", "double", "" },
         Expected{ "smoothing", "integer", "" }, Expected{ "beam", "integer", "" },
         Expected{ "outputModel", "geometry", "output" },
         Expected{ "outputReport", "file", "output" } })
  {
    ASSERT_EQ(byName.count(e.name), 1u) << e.name;
    const ModuleParameter& p = byName[e.name];
    EXPECT_EQ(p.GetTag(), e.tag) << e.name;
    EXPECT_EQ(p.GetChannel(), e.channel) << e.name;
    EXPECT_EQ(p.GetLongFlag(), e.name) << e.name << ": every parameter is passed by its flag";
  }
  EXPECT_EQ(byName.size(), 11u);
  EXPECT_EQ(byName["curves"].GetMultiple(), "true") << "one file per closed-curve node";
  EXPECT_EQ(byName["curves"].GetType(), "any");
  EXPECT_EQ(byName["inputVolume"].GetType(), "scalar");
  EXPECT_EQ(byName["outputModel"].GetType(), "model");
  EXPECT_EQ(byName["genus"].GetDefault(), "0");
  EXPECT_EQ(byName["beta"].GetDefault(), "100");
  EXPECT_EQ(byName["priorBeta"].GetDefault(), "100");
  EXPECT_EQ(byName["curveSmoothing"].GetDefault(), "0");
  EXPECT_EQ(byName["meshDensity"].GetDefault(), "0.04");
  EXPECT_EQ(byName["smoothing"].GetDefault(), "3");
}
