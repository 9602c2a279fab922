// Several labelled structures (organs) from one set of cross-sections: one closed surface per
// label, each of its own genus.
//
// The paper's method is binary, and this runs it once per label (reconstruction.h) on that
// label's curves with every plane kept, so that each label's surface is exactly the one the
// binary method gives it alone (validated and repaired with its own tolerances). Before that
// the whole set is checked for curves of different labels that cross on a plane (an error:
// different materials must not overlap; curves that only touch are not), as read and after
// each label's own repairs. The
// surfaces are built independently:
// where two labels' curves lie close, their surfaces may meet between the planes. That is
// checked (exact triangle-pair tests between the surfaces) and reported per pair of labels as
// a warning; it is not prevented (a joint reconstruction of all labels, the paper's
// multi-labelled extension, is not implemented).
#ifndef tcr_multi_label_reconstruction_h
#define tcr_multi_label_reconstruction_h

#include "pipeline/reconstruction.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace tcr
{

struct LabelReconstruction
{
  int label = 0;
  int genus = 0; // the target
  ReconstructionResult result;
};

struct LabelSurfaceContact
{
  int label = 0;
  int otherLabel = 0;
  int trianglePairs = 0; // intersecting pairs, one triangle of each surface
};

struct MultiLabelResult
{
  ReconstructionStatus status = ReconstructionStatus::Failed;
  std::string message; // for a failure, prefixed with the label ("label 4: ...")
  int failedLabel = 0; // the label whose reconstruction failed, 0 when none did
  std::vector<std::string> warnings; // every label's, label-prefixed; contacts
  std::vector<LabelReconstruction> labels; // in increasing label order
  std::vector<LabelSurfaceContact> contacts; // pairs of labels whose surfaces intersect
  bool contactsChecked = false;
  double totalSeconds = 0.0;
};

/// Reconstructs every label of `set`. The genus of label L is genusByLabel[L], or
/// options.genus when L is not listed and options.genus >= 0; a label with no genus, or a
/// listed label without curves, is InvalidInput. `progress` covers the whole run; the first
/// label that fails stops it (all or nothing: no surface is handed out unless every label
/// succeeded).
/// @return true when every label succeeded
VTKTOPORECONLOGIC_EXPORT bool reconstruct_labels(const CrossSectionSet& set,
  const std::map<int, int>& genusByLabel, const ReconstructionOptions& options,
  const IntensitySampler& intensity, MultiLabelResult& result,
  const std::function<bool(double)>& progress = std::function<bool(double)>());

/// The pairs of labels whose surfaces intersect (exact triangle-pair tests on all surfaces at
/// once; each surface's own self-intersections are not counted).
/// @return false when the surfaces do not form meshes the test can build
VTKTOPORECONLOGIC_EXPORT bool label_surface_contacts(
  const std::vector<LabelReconstruction>& labels, std::vector<LabelSurfaceContact>& contacts);

/// The run as JSON: status, message, the whole set's validation warnings, one report per label
/// (reconstruction_report_json, with "label"), and the contacts between labels.
VTKTOPORECONLOGIC_EXPORT std::string multi_label_report_json(
  const MultiLabelResult& result, const ReconstructionOptions& options);

} // namespace tcr

#endif
