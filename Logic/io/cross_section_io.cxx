/*
 * Format dispatch and merging for read_cross_sections / write_cross_sections. Each format's
 * reader returns either a set with planes or loose curves; the loose curves of all files are
 * grouped in one pass at the end, so that curves of one slice split over several files share
 * their plane. Exceptions (bad_alloc, VTK or JSON surprises) are caught here: the entry point
 * only ever reports through its error string.
 */
#include "io/cross_section_io.h"

#include "io/contour_format.h"
#include "io/cross_section_polydata.h"
#include "io/csl_format.h"
#include "core/file_utilities.h"
#include "io/markups_format.h"

#include <vtkPolyData.h>

namespace tcr
{

namespace
{

const char* const kReadable = ".contour, .csl, .mrk.json, .json, .vtp, .vtk";
const char* const kWritable = ".contour, .csl, .mrk.json, .vtp, .vtk";

void append(CrossSectionSet& into, const CrossSectionSet& part)
{
  const int offset = static_cast<int>(into.planes.size());
  into.planes.insert(into.planes.end(), part.planes.begin(), part.planes.end());
  for (Curve curve : part.curves)
  {
    curve.plane += offset;
    into.curves.push_back(std::move(curve));
  }
}

bool read_all(const std::vector<std::string>& paths, CrossSectionSet& set, std::string* error,
  std::vector<std::string>& warnings, const PlaneGroupingOptions& options)
{
  if (paths.empty())
  {
    *error = "no input files given";
    return false;
  }
  CrossSectionSet merged;
  merged.labelsExplicit = true;
  std::vector<LooseCurve> loose;
  for (const std::string& path : paths)
  {
    const std::string extension = file_format_extension(path);
    merged.source += (merged.source.empty() ? "" : ", ") + path;
    if (extension == ".contour" || extension == ".csl")
    {
      CrossSectionSet part;
      const bool ok = extension == ".contour" ? read_contour(path, part, error, &warnings)
                                              : read_csl(path, part, error, &warnings);
      if (!ok)
      {
        return false;
      }
      merged.labelsExplicit = merged.labelsExplicit && part.labelsExplicit;
      append(merged, part);
    }
    else if (extension == ".mrk.json" || extension == ".json")
    {
      std::string text;
      if (!read_file_to_string(path, text, error) ||
        !read_markups_curves(text, path, loose, error, &warnings))
      {
        return false;
      }
    }
    else if (extension == ".vtp" || extension == ".vtk")
    {
      vtkSmartPointer<vtkPolyData> polydata = read_polydata_file(path, error);
      if (!polydata)
      {
        return false;
      }
      if (has_cross_section_arrays(polydata))
      {
        CrossSectionSet part;
        if (!from_polydata(polydata, part, error, &warnings, path, options))
        {
          return false;
        }
        merged.labelsExplicit = merged.labelsExplicit && part.labelsExplicit;
        append(merged, part);
      }
      else if (!polydata_curves(polydata, path, loose, error, &warnings))
      {
        return false;
      }
    }
    else
    {
      *error = path + ": unknown file type '" + extension + "' (readable: " + kReadable + ")";
      return false;
    }
  }
  if (!loose.empty())
  {
    merged.labelsExplicit = false;
    if (!group_curves_by_plane(loose, merged, error, options))
    {
      return false;
    }
  }
  if (merged.curves.empty() && merged.planes.empty())
  {
    *error = merged.source + ": no cross-section curves found";
    return false;
  }
  set = std::move(merged);
  return true;
}

} // namespace

bool read_cross_sections(const std::vector<std::string>& paths, CrossSectionSet& set,
  std::string* error, std::vector<std::string>* warnings, const PlaneGroupingOptions& options)
{
  std::string message;
  std::vector<std::string> found;
  bool ok = false;
  try
  {
    ok = read_all(paths, set, &message, found, options);
  }
  catch (const std::bad_alloc&)
  {
    message = "out of memory while reading the cross-sections";
  }
  catch (const std::exception& e)
  {
    message = std::string("unexpected failure while reading the cross-sections: ") + e.what();
  }
  if (!ok && error)
  {
    *error = message;
  }
  if (warnings)
  {
    warnings->insert(warnings->end(), found.begin(), found.end());
  }
  return ok;
}

bool write_cross_sections(const CrossSectionSet& set, const std::string& path, std::string* error)
{
  const std::string extension = file_format_extension(path);
  std::string message;
  bool ok = false;
  try
  {
    if (extension == ".contour")
    {
      ok = write_contour(set, path, &message);
    }
    else if (extension == ".csl")
    {
      ok = write_csl(set, path, &message);
    }
    else if (extension == ".mrk.json")
    {
      ok = write_markups(set, path, &message);
    }
    else if (extension == ".vtp" || extension == ".vtk")
    {
      ok = write_polydata_file(to_polydata(set), path, &message);
    }
    else
    {
      message = path + ": unknown file type '" + extension + "' (writable: " + kWritable + ")";
    }
  }
  catch (const std::exception& e)
  {
    ok = false;
    message = path + ": unexpected failure while writing: " + e.what();
  }
  if (!ok && error)
  {
    *error = message;
  }
  return ok;
}

bool can_read_cross_sections(const std::string& path)
{
  const std::string e = file_format_extension(path);
  return e == ".contour" || e == ".csl" || e == ".mrk.json" || e == ".json" || e == ".vtp" ||
    e == ".vtk";
}

bool can_write_cross_sections(const std::string& path)
{
  const std::string e = file_format_extension(path);
  return e == ".contour" || e == ".csl" || e == ".mrk.json" || e == ".vtp" || e == ".vtk";
}

} // namespace tcr
