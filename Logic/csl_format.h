// Reader and writer of the Bermano / OReX ".csl" cross-section text format:
//
//   CSLC
//   nPlanes nLabels
//   planeIndex nVertices nComponents a b c d     per plane; points satisfy a x + b y + c z + d = 0
//   x y z                                        nVertices lines
//   nVertsInComponent label i0 i1 ...            nComponents lines: one closed curve each, as a
//                                                cycle of 0-based vertex indices, with a label
//
// Blank lines may appear anywhere; planes with no vertices are kept (they mean "all outside").
//
// Orientation: a component is a vertex cycle whose direction the format does not define, and
// no .csl file was available to measure one. The reader therefore decides inside and outside by
// nesting on each plane: a curve inside an even number of other curves of its plane bounds
// material and is turned counter-clockwise about the plane normal, one inside an odd number is
// a hole and is turned clockwise. Labels are used only to refuse multi-material input (more than
// one distinct non-zero label); every curve gets the file's one material label (1 when all are
// 0). Because the sides come from nesting, labelsExplicit is false. The sign of d is chosen per
// plane as in the .contour reader (plane_equation.h). planeIndex is read but not used: planes
// keep their order in the file.
#ifndef tcr_csl_format_h
#define tcr_csl_format_h

#include "cross_section_set.h"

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
/// order (so a curve's orientation survives for readers that use it).
VTKTOPORECONLOGIC_EXPORT bool write_csl(
  const CrossSectionSet& set, const std::string& path, std::string* error = nullptr);

} // namespace tcr

#endif
