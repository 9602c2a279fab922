// Several materials in one cross-section set (organs of one scan): the labels present and the
// binary set of one label. The paper's method is binary; a set with several labels is solved
// one label at a time (multi_label_reconstruction.h), each label's curves nested and crossed
// among themselves (validate_cross_sections.h).
#ifndef tcr_label_sets_h
#define tcr_label_sets_h

#include "core/cross_section_set.h"

#include <string>
#include <vector>

namespace tcr
{

/// The distinct labels of the set's curves, in increasing order.
VTKTOPORECONLOGIC_EXPORT std::vector<int> material_labels(const CrossSectionSet& set);

/// The curves of `label` with every plane of `set` (a plane without curves of the label still
/// says "this label is absent here" and still cuts cells), labels and orientation kept.
/// source becomes "<source> (label L)".
VTKTOPORECONLOGIC_EXPORT CrossSectionSet select_label(const CrossSectionSet& set, int label);

/// "1, 4 and 7" for messages.
VTKTOPORECONLOGIC_EXPORT std::string labels_text(const std::vector<int>& labels);

} // namespace tcr

#endif
