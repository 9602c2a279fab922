// Reading and writing the intensity volume that guides the random walk (paper Eq. 2).
//
// Formats, by file name extension (case-insensitive):
//   .nrrd, .nhdr        NRRD (attached or detached header), through ITK
//   .nii, .nii.gz       NIfTI-1, through ITK
//   .mha, .mhd          MetaImage (attached or detached header), through ITK
//   .vti                VTK XML image data, through VTK
//
// Coordinates: the returned image is in world RAS millimetres (Docs/Design.md), with origin,
// spacing and direction matrix set so that vtkImageData::TransformIndexToPhysicalPoint gives the
// RAS position of a voxel: a point picked in 3D Slicer lands on the same voxel. ITK's physical
// space is LPS, so origin and direction are converted (RAS = diag(-1, -1, 1) * LPS) on the way
// in and back on the way out; .vti files are taken to be RAS already (they have no space tag).
// The returned image always has its extent starting at (0, 0, 0). Details in Docs/Volumes.md.
//
// Scalars keep their stored type (unsigned char ... double; a NIfTI file with a scale slope is
// read as float, as ITK does), one component, point data named "ImageScalars".
//
// Refused, with a message that names the file: missing or unreadable files, unsupported
// extensions, truncated data, 2D images, 4D images with more than one frame (a trailing axis of
// size 1 is dropped), more than one component per voxel (RGB, vector, tensor images), and
// NaN or infinite values.
#ifndef tcr_volume_io_h
#define tcr_volume_io_h

#include "vtkTopoReconLogicModule.h"

#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <string>

class vtkImageData;

namespace tcr
{

/// The extensions read_intensity_volume and write_intensity_volume accept, for messages and
/// file dialogs: ".nrrd, .nhdr, .nii, .nii.gz, .mha, .mhd, .vti".
VTKTOPORECONLOGIC_EXPORT std::string intensity_volume_extensions();

/// Reads a scalar 3D volume. Returns nullptr on failure with "path: reason" in `error`.
VTKTOPORECONLOGIC_EXPORT vtkSmartPointer<vtkImageData> read_intensity_volume(
  const std::string& path, std::string* error = nullptr);

/// Reads a scalar volume and normalises it for the random walk (image_sampling.h): the
/// sampler the exploration takes, sharing ownership of the normalised grid. Returns an empty
/// function on failure with "path: reason" in `error`.
VTKTOPORECONLOGIC_EXPORT std::function<double(const std::array<double, 3>&)>
read_intensity_sampler(const std::string& path, std::string* error = nullptr);

/// Writes the image's point scalars (one component required), keeping the scalar type, with
/// world RAS geometry converted to the file's convention (LPS for the ITK formats). NRRD and
/// MetaImage data are gzip-compressed, NIfTI only for .nii.gz. The write is atomic: the files
/// are written in a temporary folder beside the target and renamed into place only when
/// complete, so a failure leaves no partial file (an existing file stays as it was). For the
/// detached formats (.nhdr, .mhd) the data file (same base name, .raw.gz / .zraw) is moved
/// first and the header last. Returns false on failure with "path: reason" in `error`.
VTKTOPORECONLOGIC_EXPORT bool write_intensity_volume(
  vtkImageData* image, const std::string& path, std::string* error = nullptr);

} // namespace tcr

#endif
