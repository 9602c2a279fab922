/*
 * Slicer markups (.mrk.json) reading and writing; see markups_format.h for what is accepted.
 * The JSON is parsed whole with nlohmann::json (files are small); structural problems are
 * reported with the markup index and name and the control point index.
 */
#include "io/markups_format.h"

#include "core/file_utilities.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>

namespace tcr
{

namespace
{

using json = nlohmann::json;

struct Failure
{
  std::string message;
};

std::string markup_name(const std::string& source, std::size_t k, const json& markup)
{
  std::string name = source + ", markup " + std::to_string(k);
  const auto it = markup.find("name");
  if (it != markup.end() && it->is_string())
  {
    name += " ('" + it->get<std::string>() + "')";
  }
  return name;
}

std::string string_field(const json& object, const char* key, const std::string& fallback,
  const std::string& where)
{
  const auto it = object.find(key);
  if (it == object.end() || it->is_null())
  {
    return fallback;
  }
  if (!it->is_string())
  {
    throw Failure{ where + ": '" + key + "' is not a string" };
  }
  return it->get<std::string>();
}

void read_curve(const json& markup, const std::string& name, LooseCurve& curve,
  std::vector<std::string>& warnings)
{
  const std::string system = string_field(markup, "coordinateSystem", "LPS", name);
  if (system != "LPS" && system != "RAS")
  {
    throw Failure{ name + ": coordinateSystem '" + system + "' is not supported (LPS or RAS)" };
  }
  const std::string units = string_field(markup, "coordinateUnits", "mm", name);
  if (units != "mm")
  {
    throw Failure{ name + ": coordinateUnits '" + units + "' is not supported (mm)" };
  }
  const bool lps = system == "LPS";
  const auto points = markup.find("controlPoints");
  if (points == markup.end() || points->is_null())
  {
    throw Failure{ name + ": no controlPoints" };
  }
  if (!points->is_array())
  {
    throw Failure{ name + ": 'controlPoints' is not an array" };
  }
  std::map<std::string, int> skipped; // positionStatus -> count, for one warning per markup
  for (std::size_t i = 0; i < points->size(); ++i)
  {
    const json& point = (*points)[i];
    const std::string where = name + ", control point " + std::to_string(i);
    if (!point.is_object())
    {
      throw Failure{ where + ": not a JSON object" };
    }
    const std::string status = string_field(point, "positionStatus", "defined", where);
    if (status != "defined")
    {
      ++skipped[status];
      continue;
    }
    const auto position = point.find("position");
    if (position == point.end() || !position->is_array() || position->size() != 3)
    {
      throw Failure{ where + ": 'position' is not an array of 3 numbers" };
    }
    Eigen::Vector3d x;
    for (int k = 0; k < 3; ++k)
    {
      const json& value = (*position)[k];
      if (!value.is_number() || !std::isfinite(value.get<double>()))
      {
        throw Failure{ where + ": coordinate " + std::to_string(k) +
          " is not a finite number (" + value.dump() + ")" };
      }
      x[k] = value.get<double>();
    }
    if (lps)
    {
      x.x() = -x.x();
      x.y() = -x.y();
    }
    curve.points.push_back(x);
  }
  for (const auto& entry : skipped)
  {
    warnings.push_back(name + ": " + std::to_string(entry.second) + " control point(s) with "
      "positionStatus '" + entry.first + "' have no position and were skipped");
  }
  // Slicer draws a smooth loop through three points; their polygon, which is what is used
  // here, is a triangle nobody drew. A repeated closing point does not count.
  std::size_t distinct = curve.points.size();
  if (distinct > 1 && curve.points.front() == curve.points.back())
  {
    --distinct;
  }
  if (distinct < kMinimumControlPoints)
  {
    throw Failure{ name + ": " + std::to_string(distinct) + " control points; a drawn "
      "cross-section needs at least " + std::to_string(kMinimumControlPoints) +
      " (the curve is their polygon, and " + std::to_string(distinct) +
      " points make too coarse an outline): add points along the outline in Slicer" };
  }
  curve.name = name;
}

} // namespace

bool read_markups_curves(const std::string& text, const std::string& source,
  std::vector<LooseCurve>& curves, std::string* error, std::vector<std::string>* warnings)
{
  std::vector<LooseCurve> found;
  std::vector<std::string> notes;
  try
  {
    json document;
    try
    {
      document = json::parse(text);
    }
    catch (const json::parse_error& e)
    {
      throw Failure{ source + ": not valid JSON: " + e.what() };
    }
    const auto markups = document.is_object() ? document.find("markups") : document.end();
    if (!document.is_object() || markups == document.end() || !markups->is_array())
    {
      throw Failure{ source + ": no 'markups' array; not a Slicer markups (.mrk.json) file" };
    }
    for (std::size_t k = 0; k < markups->size(); ++k)
    {
      const json& markup = (*markups)[k];
      if (!markup.is_object())
      {
        throw Failure{ source + ", markup " + std::to_string(k) + ": not a JSON object" };
      }
      const std::string name = markup_name(source, k, markup);
      const std::string type = string_field(markup, "type", "", name);
      if (type == "Curve")
      {
        throw Failure{ name + ": an open curve (type 'Curve'); cross-sections must be closed "
          "curves: make it a ClosedCurve in Slicer" };
      }
      if (type != "ClosedCurve")
      {
        notes.push_back(name + ": type '" + type + "' is not a closed curve; skipped");
        continue;
      }
      LooseCurve curve;
      read_curve(markup, name, curve, notes);
      found.push_back(std::move(curve));
    }
  }
  catch (const Failure& f)
  {
    if (error)
    {
      *error = f.message;
    }
    return false;
  }
  catch (const json::exception& e)
  {
    if (error)
    {
      *error = source + ": " + e.what();
    }
    return false;
  }
  curves.insert(curves.end(), found.begin(), found.end());
  if (warnings)
  {
    warnings->insert(warnings->end(), notes.begin(), notes.end());
  }
  return true;
}

bool read_markups(const std::vector<std::string>& paths, CrossSectionSet& set,
  std::string* error, std::vector<std::string>* warnings, const PlaneGroupingOptions& options)
{
  std::vector<LooseCurve> curves;
  std::vector<std::string> notes;
  std::string source;
  for (const std::string& path : paths)
  {
    std::string text;
    if (!read_file_to_string(path, text, error) ||
      !read_markups_curves(text, path, curves, error, &notes))
    {
      return false;
    }
    source += (source.empty() ? "" : ", ") + path;
  }
  if (curves.empty())
  {
    if (error)
    {
      *error = (source.empty() ? std::string("no files given") : source) +
        ": no closed curves (ClosedCurve markups) found";
    }
    return false;
  }
  CrossSectionSet result;
  if (!group_curves_by_plane(curves, result, error, options))
  {
    return false;
  }
  result.source = source;
  result.labelsExplicit = false;
  set = std::move(result);
  if (warnings)
  {
    warnings->insert(warnings->end(), notes.begin(), notes.end());
  }
  return true;
}

bool write_markups(const CrossSectionSet& set, const std::string& path, std::string* error)
{
  json markups = json::array();
  for (std::size_t c = 0; c < set.curves.size(); ++c)
  {
    const std::string name = "Section_" + std::to_string(c);
    json points = json::array();
    for (std::size_t k = 0; k < set.curves[c].points.size(); ++k)
    {
      const Eigen::Vector3d& x = set.curves[c].points[k];
      if (!x.allFinite())
      {
        if (error)
        {
          *error = path + ": curve " + std::to_string(c) + ", point " + std::to_string(k) +
            ": non-finite coordinates";
        }
        return false;
      }
      points.push_back({ { "id", std::to_string(k + 1) },
        { "label", name + "-" + std::to_string(k + 1) }, { "position", { x.x(), x.y(), x.z() } },
        { "positionStatus", "defined" } });
    }
    markups.push_back({ { "type", "ClosedCurve" }, { "name", name },
      { "coordinateSystem", "RAS" }, { "coordinateUnits", "mm" },
      { "controlPoints", std::move(points) } });
  }
  const json document = { { "@schema",
                            "https://raw.githubusercontent.com/slicer/slicer/master/Modules/"
                            "Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#" },
    { "markups", std::move(markups) } };
  return write_stream_atomically(path,
    [&document](std::ostream& out, std::string*) {
      out << document.dump(2) << "\n";
      return true;
    },
    error);
}

} // namespace tcr
