// One surface per label; see multi_label_reconstruction.h.
#include "pipeline/multi_label_reconstruction.h"

#include "pipeline/label_sets.h"
#include "surfacing/surface_checks.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>

namespace tcr
{

// All surfaces as one mesh, whose intersecting triangle pairs are attributed to their labels.
bool label_surface_contacts(
  const std::vector<LabelReconstruction>& labels, std::vector<LabelSurfaceContact>& contacts)
{
  contacts.clear();
  TriangleSurface all;
  std::vector<int> firstTriangle;
  for (const LabelReconstruction& l : labels)
  {
    const TriangleSurface& s = l.result.surface.surface;
    const int base = static_cast<int>(all.points.size());
    firstTriangle.push_back(static_cast<int>(all.triangles.size()));
    all.points.insert(all.points.end(), s.points.begin(), s.points.end());
    for (const std::array<int, 3>& t : s.triangles)
    {
      all.triangles.push_back({ t[0] + base, t[1] + base, t[2] + base });
    }
  }
  std::vector<std::pair<int, int>> pairs;
  if (!self_intersecting_pairs(all, pairs))
  {
    return false;
  }
  auto owner = [&](int triangle) {
    return static_cast<int>(
      std::upper_bound(firstTriangle.begin(), firstTriangle.end(), triangle) -
      firstTriangle.begin() - 1);
  };
  std::map<std::pair<int, int>, int> count;
  for (const auto& [a, b] : pairs)
  {
    const int la = owner(a), lb = owner(b);
    if (la != lb)
    {
      ++count[{ std::min(la, lb), std::max(la, lb) }];
    }
  }
  for (const auto& [key, n] : count)
  {
    contacts.push_back({ labels[key.first].label, labels[key.second].label, n });
  }
  return true;
}

bool reconstruct_labels(const CrossSectionSet& input, const std::map<int, int>& genusByLabel,
  const ReconstructionOptions& options, const IntensitySampler& intensity,
  MultiLabelResult& result, const std::function<bool(double)>& progress)
{
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  result = MultiLabelResult();
  auto finish = [&](ReconstructionStatus status, const std::string& message) {
    result.status = status;
    result.message = message;
    result.totalSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (status != ReconstructionStatus::Success)
    {
      for (LabelReconstruction& l : result.labels)
      {
        l.result.surface = GluedSurface(); // all or nothing
      }
    }
    return status == ReconstructionStatus::Success;
  };

  const std::vector<int> labels = material_labels(input);
  if (labels.empty())
  {
    return finish(ReconstructionStatus::InvalidInput, "the input holds no curves");
  }
  for (const auto& [label, genus] : genusByLabel)
  {
    if (!std::binary_search(labels.begin(), labels.end(), label))
    {
      return finish(ReconstructionStatus::InvalidInput,
        "a genus is given for label " + std::to_string(label) + ", which has no curves (the "
          "curves have labels " + labels_text(labels) + ")");
    }
  }
  std::vector<int> genera;
  for (int label : labels)
  {
    const auto it = genusByLabel.find(label);
    const int genus = it != genusByLabel.end() ? it->second : options.genus;
    if (genus < 0)
    {
      return finish(ReconstructionStatus::InvalidInput,
        "no genus is given for label " + std::to_string(label) + " (the curves have labels " +
          labels_text(labels) + "; give one genus for all, or one per label as 1:0,4:1)");
    }
    genera.push_back(genus);
  }

  // Curves of different labels must not cross on a plane; that needs the whole set. Everything
  // else is each label's own business (its run validates and repairs it with its own
  // tolerances, so that a label's surface is exactly what the binary method gives it alone).
  // Repair on (on copies): curves of two labels that only touch are moved apart there and are
  // not an error (their surfaces may then touch, which the contact test reports); curves that
  // cross are.
  const ValidationOptions& check = options.validation;
  // The first error where two labels' curves cross, or "".
  const auto labels_meet = [&](const CrossSectionSet& curves, const std::string& when) {
    CrossSectionSet copy = curves;
    const ValidationReport report = validate_cross_sections(copy, check);
    for (const Finding& f : report.findings)
    {
      if (f.code == "curves-cross" && f.curve >= 0 && f.otherCurve >= 0 &&
        curves.curves[f.curve].label != curves.curves[f.otherCurve].label)
      {
        return f.message + when + ": they bound different materials (labels " +
          std::to_string(curves.curves[f.curve].label) + " and " +
          std::to_string(curves.curves[f.otherCurve].label) + "), which must not cross";
      }
    }
    return std::string();
  };
  std::string meet = labels_meet(input, "");
  if (meet.empty())
  {
    // Each label's repairs (moved apart, snapped, cut) do not see the other labels: check the
    // repaired curves together too. A label whose own validation fails is left to its run.
    CrossSectionSet repaired;
    repaired.planes = input.planes;
    repaired.source = input.source;
    for (int label : labels)
    {
      CrossSectionSet one = select_label(input, label);
      if (validate_cross_sections(one, options.validation).ok())
      {
        repaired.curves.insert(repaired.curves.end(), one.curves.begin(), one.curves.end());
      }
    }
    meet = labels_meet(repaired, options.validation.curveSmoothing > 0.0
        ? " after each label's own repairs and curve smoothing (curves numbered label by label)"
        : " after each label's own repairs (curves numbered label by label)");
  }
  if (!meet.empty())
  {
    return finish(ReconstructionStatus::InvalidInput, meet);
  }
  const CrossSectionSet& set = input;

  // Progress by each label's share of the curve vertices (exploration follows them).
  const double total = static_cast<double>(std::max<std::size_t>(set.vertex_count(), 1));
  double done = 0.0;
  for (std::size_t k = 0; k < labels.size(); ++k)
  {
    LabelReconstruction run;
    run.label = labels[k];
    run.genus = genera[k];
    const CrossSectionSet one = select_label(set, labels[k]);
    const double share = static_cast<double>(one.vertex_count()) / total;
    ReconstructionOptions labelOptions = options;
    labelOptions.genus = run.genus;
    // Messages that name the label's set ("organs.csl (label 4): curve 3 ...", numbered within
    // the label) already say which label; the others get it in front.
    const auto named = [&](const std::string& message) {
      return message.rfind(one.source, 0) == 0
        ? message
        : "label " + std::to_string(run.label) + ": " + message;
    };
    const bool ok = reconstruct(one, labelOptions, intensity, run.result,
      [&](double fraction) { return !progress || progress(done + share * fraction); });
    done += share;
    for (const std::string& w : run.result.warnings)
    {
      result.warnings.push_back(named(w));
    }
    if (!run.result.fairingMessage.empty())
    {
      result.warnings.push_back(named(run.result.fairingMessage));
    }
    const ReconstructionStatus status = run.result.status;
    const std::string message = run.result.message;
    result.labels.push_back(std::move(run));
    if (!ok)
    {
      result.failedLabel = labels[k];
      return finish(status, named(message));
    }
  }

  result.contactsChecked = label_surface_contacts(result.labels, result.contacts);
  for (const LabelSurfaceContact& c : result.contacts)
  {
    result.warnings.push_back("the surfaces of labels " + std::to_string(c.label) + " and " +
      std::to_string(c.otherLabel) + " intersect (" + std::to_string(c.trianglePairs) +
      " pairs of triangles): each label is reconstructed on its own, and their curves lie "
      "close there; more sections between them separate them");
  }
  if (progress)
  {
    progress(1.0);
  }
  return finish(ReconstructionStatus::Success, "");
}

std::string multi_label_report_json(const MultiLabelResult& r, const ReconstructionOptions& o)
{
  nlohmann::ordered_json j;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  if (r.failedLabel != 0)
  {
    j["failedLabel"] = r.failedLabel;
  }
  j["seconds"] = r.totalSeconds;
  nlohmann::ordered_json labels = nlohmann::ordered_json::array();
  for (const LabelReconstruction& l : r.labels)
  {
    ReconstructionOptions labelOptions = o;
    labelOptions.genus = l.genus;
    nlohmann::ordered_json one;
    one["label"] = l.label;
    const nlohmann::ordered_json report =
      nlohmann::ordered_json::parse(reconstruction_report_json(l.result, labelOptions));
    for (const auto& item : report.items())
    {
      one[item.key()] = item.value();
    }
    labels.push_back(std::move(one));
  }
  j["labels"] = std::move(labels);
  nlohmann::ordered_json contacts = nlohmann::ordered_json::array();
  for (const LabelSurfaceContact& c : r.contacts)
  {
    contacts.push_back({ { "label", c.label }, { "otherLabel", c.otherLabel },
      { "trianglePairs", c.trianglePairs } });
  }
  j["contactsChecked"] = r.contactsChecked;
  j["contacts"] = std::move(contacts);
  j["warnings"] = r.warnings;
  return j.dump(2);
}

} // namespace tcr
