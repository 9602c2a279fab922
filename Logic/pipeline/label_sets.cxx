// Splitting a cross-section set by label; see label_sets.h.
#include "pipeline/label_sets.h"

#include <algorithm>

namespace tcr
{

std::vector<int> material_labels(const CrossSectionSet& set)
{
  std::vector<int> labels;
  for (const Curve& c : set.curves)
  {
    labels.push_back(c.label);
  }
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  return labels;
}

CrossSectionSet select_label(const CrossSectionSet& set, int label)
{
  CrossSectionSet one;
  one.planes = set.planes;
  one.labelsExplicit = set.labelsExplicit;
  one.source = set.source.empty() ? "label " + std::to_string(label)
                                  : set.source + " (label " + std::to_string(label) + ")";
  for (const Curve& c : set.curves)
  {
    if (c.label == label)
    {
      one.curves.push_back(c);
    }
  }
  return one;
}

std::string labels_text(const std::vector<int>& labels)
{
  std::string text;
  for (std::size_t k = 0; k < labels.size(); ++k)
  {
    text += (k == 0 ? "" : k + 1 == labels.size() ? " and " : ", ") + std::to_string(labels[k]);
  }
  return text;
}

} // namespace tcr
