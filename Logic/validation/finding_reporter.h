// How validation passes word their findings: printf-style text, points as (x, y, z), and the
// Reporter that prefixes the set's source and appends a Finding. Internal to validation/.
#ifndef tcr_finding_reporter_h
#define tcr_finding_reporter_h

#include "validation/validate_cross_sections.h"

#include <Eigen/Core>

#include <cstdarg>
#include <cstdio>
#include <string>

namespace tcr
{
namespace validation
{

inline std::string fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
inline std::string fmt(const char* format, ...)
{
  char buffer[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return buffer;
}

inline std::string point_text(const Eigen::Vector3d& p)
{
  return fmt("(%.4g, %.4g, %.4g)", p.x(), p.y(), p.z());
}

// Messages number planes, curves and vertices from 1, as a user counts them in a file or a
// Slicer scene; the Finding fields keep 0-based indices for programs.
struct Reporter
{
  ValidationReport& report;
  std::string source;

  Finding& add(Severity s, const std::string& code, const std::string& message)
  {
    Finding f;
    f.severity = s;
    f.code = code;
    f.message = source.empty() ? message : source + ": " + message;
    report.findings.push_back(f);
    return report.findings.back();
  }
};

} // namespace validation
} // namespace tcr

#endif
