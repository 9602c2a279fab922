// Reader and writer of the Bermano / OReX ".csl" cross-section text format:
//
//   CSLC
//   nPlanes nLabels
//   planeIndex nVertices nComponents a b c d     per plane; points satisfy a x + b y + c z + d = 0
//   x y z                                        nVertices lines
//   nVerts[hP] label i0 i1 ...                   nComponents lines: one closed curve each, as a
//                                                cycle of 0-based vertex indices, with a label;
//                                                "85h1" marks a hole lying in component 1 of
//                                                the same plane (0-based)
//
// Blank lines may appear anywhere; planes with no vertices are kept (they mean "all outside").
//
// Orientation: the format's authors (OReX, sampling/CSL.py) write material curves
// counter-clockwise and holes clockwise, about a normal they do not state; the reader does not
// rely on it. Inside and outside come from nesting among the curves of one label on each plane:
// a curve inside an even number of them bounds material and is turned counter-clockwise about
// the plane normal, one inside an odd number is a hole and is turned clockwise. A marked hole
// must lie inside its parent (else an error with its line) and takes its parent's label (its
// own must be 0 or the same). Labels: several materials are read (one binary problem each,
// label_sets.h); a component with label 0 that is not a hole belongs to the labelled curve
// around it, or, around none, to the file's one material (1 when every label is 0; an error
// when the file has several). Because the sides come from nesting, labelsExplicit is false.
//
// Two components may share a vertex (curves touching at a point, as two lobes of a
// segmentation do): each gets its own copy, and validation separates them. A component that
// uses a vertex twice is an error. Planes: the sign of d is chosen per plane as in the .contour
// reader, and a noisy equation is replaced by the plane fitted to the vertices, which are
// projected onto it (plane_equation.h, with a warning). planeIndex is read but not used: planes
// keep their order in the file.
#ifndef tcr_csl_format_h
#define tcr_csl_format_h

#include "core/cross_section_set.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace tcr
{

/// Reads a .csl file into `set` (replaced on success, untouched on failure).
/// @param[out] error     "file:line: message" on failure
/// @param[out] warnings  appended with non-fatal findings (refitted planes)
VTKTOPORECONLOGIC_EXPORT bool read_csl(const std::string& path, CrossSectionSet& set,
  std::string* error = nullptr, std::vector<std::string>* warnings = nullptr);

/// \overload Reads from a stream; `source` names it in messages.
VTKTOPORECONLOGIC_EXPORT bool read_csl_stream(std::istream& in, const std::string& source,
  CrossSectionSet& set, std::string* error = nullptr,
  std::vector<std::string>* warnings = nullptr);

/// Writes `set` as .csl, atomically. planeIndex is written 1-based, nLabels as the largest label
/// plus one (2 for binary data), every component with its curve's label, vertices in curve
/// order (so a curve's orientation survives for readers that use it); a clockwise curve inside
/// a counter-clockwise one of its label is written as a hole of it ("nh<parent>").
VTKTOPORECONLOGIC_EXPORT bool write_csl(
  const CrossSectionSet& set, const std::string& path, std::string* error = nullptr);

} // namespace tcr

#endif
