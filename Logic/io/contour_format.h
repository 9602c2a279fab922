// Reader and writer of the Ctr2Suf / CycleGrouping ".contour" text format (the format of the
// paper's own examples). Layout, whitespace separated:
//
//   N                  number of planes
//   a b c d            per plane: its points satisfy a x + b y + c z + d = 0
//   nv ne              vertex and edge counts of the plane
//   x y z              nv vertices
//   i j l1 l2          ne edges: 0-based vertex indices, label on the left and on the right of
//                      the directed edge i -> j seen from the tip of (a, b, c)
//
// Label sides were measured on the eight shipped examples: every edge there is "0 1", outer
// boundaries run clockwise about (a, b, c) and holes counter-clockwise, so l1 is the label on
// the left. The reader builds closed cycles from the edges and turns each one so that its
// non-zero label is on the left (our convention, cross_section_set.h); the writer emits edges
// the way the shipped files do (outer boundaries clockwise, "0 L"), so that the authors' own
// program reads our files.
//
// The sign of d: some tools write the opposite sign. Per plane the reader keeps the sign whose
// plane fits the vertices (within 1e-4 of the vertices' bounding-box diagonal); if neither does,
// it refits the plane to the vertices and projects them onto it (warning, with the longest
// move) when they lie within 1 % of their size of the fitted plane (noise) and the refit normal
// is within ~8 degrees of (a, b, c), and refuses the file otherwise (plane_equation.h).
//
// Labels: every curve bounds one material against the outside (label 0); different curves may
// bound different materials (several organs), an edge between two materials is refused.
#ifndef tcr_contour_format_h
#define tcr_contour_format_h

#include "core/cross_section_set.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace tcr
{

/// Reads a .contour file into `set` (replaced on success, untouched on failure).
/// Plane i of the file is plane i of the set; its origin is the point of the plane nearest to
/// the world origin (or the vertices' centroid when the plane was refitted), its normal the unit
/// (a, b, c). Curves are numbered plane by plane, each starting at its lowest vertex index.
/// labelsExplicit is set to true.
/// @param[out] error     "file:line: message" on failure (file, line, plane, vertex named)
/// @param[out] warnings  appended with non-fatal findings (refitted planes, unused vertices)
/// @return true on success
VTKTOPORECONLOGIC_EXPORT bool read_contour(const std::string& path, CrossSectionSet& set,
  std::string* error = nullptr, std::vector<std::string>* warnings = nullptr);

/// \overload Reads from a stream; `source` names it in messages.
VTKTOPORECONLOGIC_EXPORT bool read_contour_stream(std::istream& in, const std::string& source,
  CrossSectionSet& set, std::string* error = nullptr,
  std::vector<std::string>* warnings = nullptr);

/// Writes `set` as .contour, atomically (a temporary file renamed into place; a failure leaves
/// no file and keeps an existing one). Numbers are written in their shortest exact form, so
/// read_contour(write_contour(x)) gives back the same points, planes, labels and curve order
/// (curves sorted by plane). Refuses curves with label <= 0, fewer than 3 points, a plane index
/// out of range or non-finite coordinates.
VTKTOPORECONLOGIC_EXPORT bool write_contour(
  const CrossSectionSet& set, const std::string& path, std::string* error = nullptr);

/// \overload Writes to a stream (not atomic; may stop half-way on an error).
VTKTOPORECONLOGIC_EXPORT bool write_contour_stream(
  const CrossSectionSet& set, std::ostream& out, std::string* error = nullptr);

} // namespace tcr

#endif
