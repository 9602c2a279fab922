// `toporecon generate SHAPE --planes SPEC -o FILE`: cross-sections of a synthetic shape of
// known genus, validated (crossing points shared) before they are written.
#include "cli_args.h"
#include "cli_io.h"
#include "commands.h"

#include "fixtures/slice_shape.h"
#include "fixtures/synthetic_volume.h"
#include "io/volume_io.h"

#include <vtkImageData.h>

#include <iostream>

namespace toporecon
{

const char* const kGenerateUsage =
  "usage: toporecon generate SHAPE --planes SPEC -o FILE [--resolution R]\n"
  "  SHAPE: sphere, torus, double-torus, trefoil, genus3, cup; several joined by ','\n"
  "         (torus,sphere) stand side by side, --gap G mm apart (default 15), and their\n"
  "         curves get labels 1, 2, ... (one surface per label when reconstructed)\n"
  "  SPEC:  parallel:N[:x|y|z|DX,DY,DZ]  N evenly spaced parallel planes\n"
  "         orthogonal[:K]               K planes per axis (3K in all)\n"
  "         oblique:N[:SEED]             N random oblique planes, reproducible from SEED\n"
  "         several specs joined by '+', e.g. parallel:5:z+oblique:2:7\n"
  "  FILE:  .contour, .vtp, .vtk, .csl or .mrk.json\n"
  "  --resolution R  marching-squares cell size relative to the shape's size\n";

int generate_command(const std::vector<std::string>& argv)
{
  const Args args(argv,
    { "planes", "output", "resolution", "volume", "volume-spacing", "noise", "seed", "gap" }, {});
  if (args.positional().size() != 1)
  {
    throw UsageError("generate takes one shape name (or several joined by ',')");
  }
  const std::string output = args.require("output");
  std::string error;
  // "torus,sphere": shapes side by side, one label each.
  std::vector<tcr::ImplicitShape> shapes;
  const std::string names = args.positional()[0];
  for (std::size_t begin = 0; begin <= names.size();)
  {
    const std::size_t end = std::min(names.find(',', begin), names.size());
    shapes.push_back(tcr::make_shape(names.substr(begin, end - begin), &error));
    if (!error.empty())
    {
      throw UsageError(error);
    }
    begin = end + 1;
  }
  const double gap = args.get_double("gap", 15.0);
  if (!(gap > 0))
  {
    throw UsageError("--gap must be positive");
  }
  const tcr::ImplicitShape shape =
    shapes.size() == 1 ? shapes[0] : tcr::side_by_side(shapes, gap);
  tcr::SliceOptions options;
  if (args.has("resolution"))
  {
    options.relativeResolution = args.get_double("resolution", options.relativeResolution);
    if (!(options.relativeResolution > 0 && options.relativeResolution < 0.5))
    {
      throw UsageError("--resolution must lie between 0 and 0.5");
    }
  }
  const tcr::CrossSectionSet set = shapes.size() == 1
    ? tcr::generate_cross_sections(shape, args.require("planes"), options, &error)
    : tcr::generate_labelled_cross_sections(shapes, gap, args.require("planes"), options, &error);
  if (!error.empty())
  {
    throw InputError(error);
  }
  vtkSmartPointer<vtkImageData> volume;
  if (args.has("volume"))
  {
    const std::string name = args.get("volume");
    bool known = false;
    for (const char* ext : { ".nrrd", ".nhdr", ".nii", ".nii.gz", ".mha", ".mhd", ".vti" })
    {
      const std::string e(ext);
      known = known || (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0);
    }
    if (!known)
    {
      throw UsageError("--volume needs one of " + tcr::intensity_volume_extensions());
    }
    volume = tcr::shape_volume(shape, args.get_double("volume-spacing", 1.0),
      args.get_double("noise", 0.1), static_cast<unsigned>(args.get_int("seed", 1)), &error);
    if (!volume)
    {
      throw UsageError(error);
    }
  }
  // The volume first: if it cannot be written, no curves file is left behind either.
  if (volume && !tcr::write_intensity_volume(volume, args.get("volume"), &error))
  {
    throw InputError(error);
  }
  write_output(set, output);
  std::cout << "wrote " << output << ": " << shape.name << " (genus " << shape.genus << "), "
            << set.planes.size() << " planes, " << set.curves.size() << " curves, "
            << set.vertex_count() << " vertices\n";
  return 0;
}

}
