// `toporecon inspect FILE...`: a JSON summary of the cross-sections and of their validation.
#include "cli_args.h"
#include "cli_io.h"
#include "commands.h"

#include "exploration/arrangement_exploration.h"
#include "arrangement/cross_section_arrangement.h"
#include "pipeline/label_sets.h"
#include "validation/validate_cross_sections.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace toporecon
{

const char* const kInspectUsage =
  "usage: toporecon inspect FILE... [options]\n"
  "  Reads cross-sections (.contour, .csl, .mrk.json, .vtp, .vtk; several files are merged),\n"
  "  validates them and prints a JSON summary on stdout. Exit code 0 when valid, 2 when the\n"
  "  input is invalid (the errors also go to stderr).\n"
  "options:\n"
  "  --plane-tolerance T     max distance of a point from its plane, relative to the\n"
  "                          bounding-box diagonal (default 1e-3)\n"
  "  --crossing-tolerance T  max disagreement of crossing planes' curves on their common\n"
  "                          line, relative to the diagonal (default 2e-2)\n"
  "  --smooth-curves S       smooth each curve in its plane by a Gaussian of width S along\n"
  "                          it, in the curves' units (e.g. 0.5 for mm), before the crossing\n"
  "                          lines are checked: for jittered or staircase curves, whose\n"
  "                          zigzag the surface would otherwise follow (default 0: as given)\n"
  "  --arrangement           also cut the bounding box into cells and print, per cell, its\n"
  "                          volume, face count, loop count and arcs per loop\n"
  "  --cells                 also explore every cell (TetGen mesh, random walk, contour tree)\n"
  "                          and print its candidate tiles: groups of loops, genus, score\n"
  "  --density D             face triangulation edge length, relative to the diagonal\n"
  "                          (default 0.04; with --cells)\n"
  "  --tet-volume F          largest tetrahedron, as a fraction of its cell's volume\n"
  "                          (default 5e-4; with --cells)\n"
  "  --tet-quality Q         TetGen radius-edge bound, 0 for none (default 2; with --cells)\n";

namespace
{
nlohmann::ordered_json vec(const Eigen::Vector3d& v)
{
  return nlohmann::ordered_json::array({ v.x(), v.y(), v.z() });
}

nlohmann::ordered_json finding_json(const tcr::Finding& f)
{
  nlohmann::ordered_json j;
  j["severity"] = f.severity == tcr::Severity::Error ? "error" : "warning";
  j["code"] = f.code;
  j["message"] = f.message;
  for (const auto& [key, value] : { std::pair<const char*, int>{ "plane", f.plane },
         { "curve", f.curve }, { "vertex", f.vertex }, { "otherPlane", f.otherPlane },
         { "otherCurve", f.otherCurve } })
  {
    if (value >= 0)
    {
      j[key] = value;
    }
  }
  return j;
}
}

int inspect_command(const std::vector<std::string>& argv)
{
  const Args args(argv, { "plane-tolerance", "crossing-tolerance", "smooth-curves", "density", "tet-volume", "tet-quality" },
    { "arrangement", "cells" });
  if (args.positional().empty())
  {
    throw UsageError("no input file");
  }
  std::vector<std::string> readerWarnings;
  tcr::CrossSectionSet set = read_input(args.positional(), &readerWarnings);
  const tcr::ValidationOptions options = validation_options(args);
  // Summarise the input as read, then validate a copy: the summary describes the file.
  const tcr::Bounds box = set.bounds();
  tcr::CrossSectionSet checked = set;
  const tcr::ValidationReport report = tcr::validate_cross_sections(checked, options);

  nlohmann::ordered_json out;
  out["files"] = args.positional();
  out["planeCount"] = set.planes.size();
  out["curveCount"] = set.curves.size();
  out["labels"] = tcr::material_labels(set);
  out["vertexCount"] = set.vertex_count();
  out["labelsExplicit"] = set.labelsExplicit;
  // What the readers repaired (refitted planes, dropped vertices), before validation's own.
  out["readerWarnings"] = readerWarnings;
  if (box.valid)
  {
    out["bounds"] = { { "min", vec(box.min) }, { "max", vec(box.max) },
      { "diagonal", box.diagonal() } };
  }
  nlohmann::ordered_json planes = nlohmann::ordered_json::array();
  for (std::size_t p = 0; p < set.planes.size(); ++p)
  {
    nlohmann::ordered_json jp;
    jp["index"] = p;
    jp["origin"] = vec(set.planes[p].origin);
    jp["normal"] = vec(set.planes[p].normal);
    nlohmann::ordered_json curves = nlohmann::ordered_json::array();
    for (const tcr::Curve& c : set.curves)
    {
      if (c.plane == static_cast<int>(p))
      {
        curves.push_back({ { "vertices", c.points.size() }, { "label", c.label },
          { "area", tcr::signed_area(set.planes[p], c) } });
      }
    }
    jp["curveCount"] = curves.size();
    jp["curves"] = curves;
    planes.push_back(jp);
  }
  out["planes"] = planes;
  nlohmann::ordered_json findings = nlohmann::ordered_json::array();
  for (const tcr::Finding& f : report.findings)
  {
    findings.push_back(finding_json(f));
  }
  out["validation"] = { { "valid", report.ok() }, { "errors", report.errors() },
    { "warnings", report.warnings() }, { "crossingPointsInserted", report.crossingPointsInserted },
      { "verticesMoved", report.verticesMoved }, { "largestMove", report.largestMove },
    { "verticesRemoved", report.verticesRemoved }, { "curvesSmoothed", report.curvesSmoothed },
    { "largestSmoothingMove", report.largestSmoothingMove },
    { "curveRoughness", report.curveRoughness }, { "suggestedSmoothing", report.suggestedSmoothing },
    { "findings", findings } };
  int status = report.ok() ? 0 : 2;
  const bool cells = args.has("cells");
  if ((args.has("arrangement") || cells) && report.ok())
  {
    tcr::Arrangement arrangement;
    std::string error;
    if (!tcr::build_arrangement(checked, tcr::ArrangementOptions(), arrangement, error))
    {
      out["arrangement"] = { { "error", error } };
      std::cerr << "error: " << error << "\n";
      status = 2;
    }
    else
    {
      if (args.has("arrangement"))
      {
        out["arrangement"] =
          nlohmann::ordered_json::parse(tcr::arrangement_summary_json(arrangement));
      }
      if (cells)
      {
        tcr::ArrangementExplorationOptions options;
        options.triangulation.density = args.get_double("density", options.triangulation.density);
        if (!(options.triangulation.density > 0 && options.triangulation.density < 1))
        {
          throw UsageError("--density must lie between 0 and 1");
        }
        tcr::CellMeshOptions& mesh = options.exploration.mesh;
        mesh.maxVolumeFraction = args.get_double("tet-volume", mesh.maxVolumeFraction);
        mesh.radiusEdgeRatio = args.get_double("tet-quality", mesh.radiusEdgeRatio);
        if (!(mesh.maxVolumeFraction > 0) || mesh.radiusEdgeRatio < 0)
        {
          throw UsageError("--tet-volume must be positive and --tet-quality not negative");
        }
        tcr::ArrangementExploration exploration;
        if (tcr::explore_arrangement(arrangement, options, tcr::IntensitySampler(), exploration, error))
        {
          out["exploration"] =
            nlohmann::ordered_json::parse(tcr::exploration_summary_json(exploration));
          for (const std::string& w : exploration.warnings)
          {
            std::cerr << "warning: " << w << "\n";
          }
        }
        else
        {
          out["exploration"] = { { "error", error } };
          std::cerr << "error: " << error << "\n";
          status = 1;
        }
      }
    }
  }
  std::cout << out.dump(2) << "\n";
  for (const tcr::Finding& f : report.findings)
  {
    if (f.severity == tcr::Severity::Error)
    {
      std::cerr << "error: " << f.message << "\n";
    }
  }
  return status;
}

}
