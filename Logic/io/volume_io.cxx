/*
 * Intensity volumes from and to files (see volume_io.h for the contract, Docs/Volumes.md for the
 * conventions).
 *
 * ITK formats go through the format's ImageIO object directly (NrrdImageIO, NiftiImageIO,
 * MetaImageIO) rather than itk::ImageFileReader<itk::Image<T, 3>>:
 *   - the IO is chosen by our extension table, not by ITK's object factories, so no factory
 *     registration (UseITK.cmake's generated code) is needed and a .nrrd is never handed to
 *     another reader that happens to claim it;
 *   - the IO reads its raw buffer into a vtkDataArray of the stored type, so no template has to
 *     be instantiated per pixel type and the scan keeps its type (short CT stays short);
 *   - the header is read first, so 2D, 4D and multi-component images are refused with a
 *     specific message before any voxel is read.
 * This is what ImageFileReader/Writer do internally for an image of the file's own pixel type.
 *
 * Geometry. ITK (like DICOM, NRRD's "left-posterior-superior" and MetaImage) describes the
 * physical point of index (i, j, k) as  p_LPS = O + D * diag(s) * (i, j, k)  with D's columns the
 * axis directions. World coordinates here are RAS, p_RAS = F p_LPS with F = diag(-1, -1, 1),
 * so O_RAS = F O and D_RAS = F D: the rows 0 and 1 of origin and direction change sign, the
 * spacing does not. NIfTI's own RAS qform/sform is converted to LPS by ITK, and back by us.
 *
 * ITK is kept in this file only: its headers are heavy and the library links it privately.
 */
#include "io/volume_io.h"

#include "core/file_utilities.h"
#include "core/image_sampling.h"

#include <itkImageIOBase.h>
#include <itkMacro.h> // itk::ExceptionObject
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace tcr
{

namespace
{

const char* const kScalarsName = "ImageScalars";

enum class Format
{
  Nrrd,
  Nifti,
  Meta,
  Vti,
  Unknown
};

bool fail(std::string* error, const std::string& message)
{
  if (error)
  {
    *error = message;
  }
  return false;
}

Format format_of(const std::string& path)
{
  std::string name = fs::path(path).filename().string();
  for (char& c : name)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  auto ends_with = [&name](const char* suffix) {
    const std::size_t n = std::strlen(suffix);
    return name.size() > n && name.compare(name.size() - n, n, suffix) == 0;
  };
  if (ends_with(".nrrd") || ends_with(".nhdr"))
  {
    return Format::Nrrd;
  }
  if (ends_with(".nii") || ends_with(".nii.gz"))
  {
    return Format::Nifti;
  }
  if (ends_with(".mha") || ends_with(".mhd"))
  {
    return Format::Meta;
  }
  if (ends_with(".vti"))
  {
    return Format::Vti;
  }
  return Format::Unknown;
}

const char* format_name(Format format)
{
  switch (format)
  {
    case Format::Nrrd:
      return "NRRD";
    case Format::Nifti:
      return "NIfTI";
    case Format::Meta:
      return "MetaImage";
    case Format::Vti:
      return "VTK XML image data";
    default:
      return "unknown";
  }
}

itk::ImageIOBase::Pointer make_io(Format format)
{
  switch (format)
  {
    case Format::Nrrd:
      return itk::NrrdImageIO::New().GetPointer();
    case Format::Nifti:
      return itk::NiftiImageIO::New().GetPointer();
    case Format::Meta:
      return itk::MetaImageIO::New().GetPointer();
    default:
      return nullptr;
  }
}

// ITK's descriptions run over several lines and often end in a newline; one line reads better
// inside our "path: reason" messages.
std::string one_line(const std::string& text)
{
  std::string out;
  bool space = false;
  for (const char c : text)
  {
    if (c == '\n' || c == '\r' || c == '\t' || c == ' ')
    {
      space = !out.empty();
      continue;
    }
    if (space)
    {
      out += ' ';
      space = false;
    }
    out += c;
  }
  return out;
}

std::string itk_message(const itk::ExceptionObject& e)
{
  const char* description = e.GetDescription();
  std::string text = one_line(description && *description ? description : e.what());
  // "ITK ERROR: NrrdImageIO(0x55d0...): Read: ..." -> "Read: ...": the address helps nobody.
  const std::string prefix = "ITK ERROR: ";
  const std::size_t object = text.find("): ");
  if (text.compare(0, prefix.size(), prefix) == 0 && object != std::string::npos)
  {
    text.erase(0, object + 3);
  }
  return text;
}

int vtk_type_of(itk::IOComponentEnum type)
{
  using C = itk::IOComponentEnum;
  switch (type)
  {
    case C::UCHAR:
      return VTK_UNSIGNED_CHAR;
    case C::CHAR:
      return VTK_SIGNED_CHAR;
    case C::USHORT:
      return VTK_UNSIGNED_SHORT;
    case C::SHORT:
      return VTK_SHORT;
    case C::UINT:
      return VTK_UNSIGNED_INT;
    case C::INT:
      return VTK_INT;
    case C::ULONG:
      return VTK_UNSIGNED_LONG;
    case C::LONG:
      return VTK_LONG;
    case C::ULONGLONG:
      return VTK_UNSIGNED_LONG_LONG;
    case C::LONGLONG:
      return VTK_LONG_LONG;
    case C::FLOAT:
      return VTK_FLOAT;
    case C::DOUBLE:
      return VTK_DOUBLE;
    default:
      return -1; // long double and unknown: no VTK array type
  }
}

bool itk_type_of(int vtkType, itk::IOComponentEnum& type)
{
  using C = itk::IOComponentEnum;
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      type = C::UCHAR;
      return true;
    case VTK_CHAR: // plain char is signed on the platforms we build for
    case VTK_SIGNED_CHAR:
      type = C::CHAR;
      return true;
    case VTK_UNSIGNED_SHORT:
      type = C::USHORT;
      return true;
    case VTK_SHORT:
      type = C::SHORT;
      return true;
    case VTK_UNSIGNED_INT:
      type = C::UINT;
      return true;
    case VTK_INT:
      type = C::INT;
      return true;
    case VTK_UNSIGNED_LONG:
      type = C::ULONG;
      return true;
    case VTK_LONG:
      type = C::LONG;
      return true;
    case VTK_UNSIGNED_LONG_LONG:
      type = C::ULONGLONG;
      return true;
    case VTK_LONG_LONG:
      type = C::LONGLONG;
      return true;
    case VTK_FLOAT:
      type = C::FLOAT;
      return true;
    case VTK_DOUBLE:
      type = C::DOUBLE;
      return true;
    default:
      return false;
  }
}

// NaN or infinite intensities would poison the normalisation (image_sampling.h) silently.
template <typename T>
vtkIdType first_non_finite(const T* values, vtkIdType n)
{
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!std::isfinite(values[i]))
    {
      return i;
    }
  }
  return -1;
}

bool check_finite(vtkDataArray* array, const std::string& path, std::string* error)
{
  const vtkIdType n = array->GetNumberOfValues();
  vtkIdType bad = -1;
  if (array->GetDataType() == VTK_FLOAT)
  {
    bad = first_non_finite(static_cast<const float*>(array->GetVoidPointer(0)), n);
  }
  else if (array->GetDataType() == VTK_DOUBLE)
  {
    bad = first_non_finite(static_cast<const double*>(array->GetVoidPointer(0)), n);
  }
  if (bad >= 0)
  {
    return fail(error, path + ": voxel " + std::to_string(bad) + " (in file order) is " +
        (std::isnan(array->GetComponent(bad, 0)) ? "NaN" : "infinite") +
        "; intensity volumes must hold finite values");
  }
  return true;
}

// Collects the text of VTK error events of the objects it observes (library code must not
// print; an observed error is not shown in the output window).
class MessageCatcher
{
public:
  MessageCatcher()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(&MessageCatcher::Callback);
  }
  void observe(vtkObject* object) { object->AddObserver(vtkCommand::ErrorEvent, this->Command); }
  vtkCommand* command() { return this->Command; }
  std::string Errors;

private:
  static void Callback(vtkObject*, unsigned long, void* client, void* data)
  {
    auto* self = static_cast<MessageCatcher*>(client);
    const std::string text = one_line(data ? static_cast<const char*>(data) : "");
    self->Errors += (self->Errors.empty() ? "" : "; ") + text;
  }
  vtkNew<vtkCallbackCommand> Command;
};

// The physical position of the image's first stored voxel: VTK's origin is that of index
// (0, 0, 0), which lies outside the data when the extent does not start at 0.
void first_voxel_position(vtkImageData* image, double position[3])
{
  int extent[6];
  image->GetExtent(extent);
  image->TransformContinuousIndexToPhysicalPoint(extent[0], extent[2], extent[4], position);
}

// An image of extent [0, n-1]^3 with the same voxels in world space as `image`, whose scalars
// are `scalars` renamed to ImageScalars.
vtkSmartPointer<vtkImageData> rebased_image(vtkImageData* image, vtkDataArray* scalars)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  int dims[3];
  image->GetDimensions(dims);
  double origin[3];
  first_voxel_position(image, origin);
  out->SetDimensions(dims);
  out->SetSpacing(image->GetSpacing());
  out->SetOrigin(origin);
  out->SetDirectionMatrix(image->GetDirectionMatrix());
  vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(scalars->NewInstance());
  copy->ShallowCopy(scalars);
  copy->SetName(kScalarsName);
  out->GetPointData()->SetScalars(copy);
  return out;
}

bool check_readable(const std::string& path, std::string* error)
{
  std::error_code ec;
  if (!fs::exists(path, ec))
  {
    return fail(error, path + ": no such file");
  }
  if (!fs::is_regular_file(path, ec))
  {
    return fail(error, path + ": not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return fail(error, path + ": cannot open the file (" + std::strerror(errno) + ")");
  }
  return true;
}

vtkSmartPointer<vtkImageData> read_itk(const std::string& path, Format format, std::string* error)
{
  itk::ImageIOBase::Pointer io = make_io(format);
  const std::string kind = format_name(format);
  if (!io->CanReadFile(path.c_str()))
  {
    fail(error, path + ": not a " + kind + " file that ITK can read (header not recognised)");
    return nullptr;
  }
  io->SetFileName(path);
  try
  {
    io->ReadImageInformation();
  }
  catch (const itk::ExceptionObject& e)
  {
    fail(error, path + ": cannot read the " + kind + " header: " + itk_message(e));
    return nullptr;
  }

  const unsigned dimension = io->GetNumberOfDimensions();
  auto size_text = [&io, dimension]() {
    std::string text;
    for (unsigned d = 0; d < dimension; ++d)
    {
      text += (d ? " x " : "") + std::to_string(io->GetDimensions(d));
    }
    return text;
  };
  if (dimension < 3)
  {
    fail(error, path + ": is a " + std::to_string(dimension) + "D image (" + size_text() +
        "); an intensity volume must be 3D");
    return nullptr;
  }
  for (unsigned d = 3; d < dimension; ++d)
  {
    // A trailing axis of size 1 (NIfTI's "one time point") is still one 3D volume.
    if (io->GetDimensions(d) > 1)
    {
      fail(error, path + ": is a " + std::to_string(dimension) + "D image (" + size_text() +
          "); an intensity volume must be one 3D volume: extract a single frame first");
      return nullptr;
    }
  }
  if (io->GetNumberOfComponents() != 1)
  {
    fail(error, path + ": has " + std::to_string(io->GetNumberOfComponents()) +
        " components per voxel (" + itk::ImageIOBase::GetPixelTypeAsString(io->GetPixelType()) +
        " pixels); an intensity volume must have one scalar per voxel");
    return nullptr;
  }
  const int vtkType = vtk_type_of(io->GetComponentType());
  if (vtkType < 0)
  {
    fail(error, path + ": unsupported voxel type " +
        itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType()));
    return nullptr;
  }

  int dims[3];
  vtkIdType count = 1;
  itk::ImageIORegion region(dimension);
  for (unsigned d = 0; d < dimension; ++d)
  {
    region.SetIndex(d, 0);
    region.SetSize(d, io->GetDimensions(d));
    if (d < 3)
    {
      dims[d] = static_cast<int>(io->GetDimensions(d));
      count *= dims[d];
    }
  }
  io->SetIORegion(region);

  vtkSmartPointer<vtkDataArray> scalars =
    vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(vtkType));
  scalars->SetName(kScalarsName);
  scalars->SetNumberOfComponents(1);
  if (!scalars->SetNumberOfValues(count))
  {
    fail(error, path + ": cannot allocate " + std::to_string(count) + " voxels");
    return nullptr;
  }
  if (static_cast<long long>(count) * scalars->GetDataTypeSize() !=
    static_cast<long long>(io->GetImageSizeInBytes()))
  {
    fail(error, path + ": the header's image size does not match its voxel count");
    return nullptr;
  }
  try
  {
    io->Read(scalars->GetVoidPointer(0));
  }
  catch (const itk::ExceptionObject& e)
  {
    fail(error, path + ": cannot read the image data (truncated or damaged file?): " +
        itk_message(e));
    return nullptr;
  }
  if (!check_finite(scalars, path, error))
  {
    return nullptr;
  }

  // LPS -> RAS: negate rows 0 and 1 of the origin and of every axis direction.
  const double flip[3] = { -1.0, -1.0, 1.0 };
  double origin[3], spacing[3];
  vtkNew<vtkMatrix3x3> direction;
  for (unsigned a = 0; a < 3; ++a)
  {
    origin[a] = flip[a] * io->GetOrigin(a) + 0.0;
    spacing[a] = io->GetSpacing(a);
    const std::vector<double> axis = io->GetDirection(a);
    for (unsigned r = 0; r < 3; ++r)
    {
      const double value = r < axis.size() ? axis[r] : (r == a ? 1.0 : 0.0);
      direction->SetElement(r, a, flip[r] * value + 0.0);
    }
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetOrigin(origin);
  image->SetSpacing(spacing);
  image->SetDirectionMatrix(direction);
  image->GetPointData()->SetScalars(scalars);
  return image;
}

vtkSmartPointer<vtkImageData> read_vti(const std::string& path, std::string* error)
{
  MessageCatcher catcher;
  vtkNew<vtkXMLImageDataReader> reader;
  catcher.observe(reader);
  catcher.observe(reader->GetExecutive());
  reader->SetParserErrorObserver(catcher.command());
  if (!reader->CanReadFile(path.c_str()))
  {
    fail(error, path + ": not a VTK XML image data file");
    return nullptr;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* output = reader->GetOutput();
  if (!catcher.Errors.empty() || reader->GetErrorCode() != 0 || !output)
  {
    fail(error, path + ": " + (catcher.Errors.empty() ? "cannot read the file" : catcher.Errors));
    return nullptr;
  }
  vtkPointData* pd = output->GetPointData();
  vtkDataArray* scalars = pd->GetScalars();
  if (!scalars && pd->GetNumberOfArrays() == 1)
  {
    scalars = pd->GetArray(0); // one unmarked array: it can only be the intensities
  }
  if (!scalars)
  {
    fail(error, path + ": has no point scalars (" + std::to_string(pd->GetNumberOfArrays()) +
        " point arrays, none marked as scalars)");
    return nullptr;
  }
  int dims[3];
  output->GetDimensions(dims);
  if (output->GetDataDimension() != 3)
  {
    fail(error, path + ": is a " + std::to_string(output->GetDataDimension()) + "D image (" +
        std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
        std::to_string(dims[2]) + "); an intensity volume must be 3D");
    return nullptr;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    fail(error, path + ": has " + std::to_string(scalars->GetNumberOfComponents()) +
        " components per voxel; an intensity volume must have one scalar per voxel");
    return nullptr;
  }
  if (!check_finite(scalars, path, error))
  {
    return nullptr;
  }
  return rebased_image(output, scalars);
}

bool write_itk(vtkImageData* image, vtkDataArray* scalars, Format format,
  const std::string& file, std::string* error)
{
  itk::IOComponentEnum type;
  if (!itk_type_of(scalars->GetDataType(), type))
  {
    return fail(error, std::string("voxel type ") + scalars->GetDataTypeAsString() +
        " cannot be written to " + format_name(format));
  }
  itk::ImageIOBase::Pointer io = make_io(format);
  int dims[3];
  double spacing[3], first[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  first_voxel_position(image, first);
  vtkMatrix3x3* m = image->GetDirectionMatrix();
  const double flip[3] = { -1.0, -1.0, 1.0 };
  io->SetNumberOfDimensions(3);
  itk::ImageIORegion region(3);
  for (unsigned a = 0; a < 3; ++a)
  {
    // ITK spacings are positive: a negative VTK spacing is the same axis pointing the other way.
    const double sign = spacing[a] < 0 ? -1.0 : 1.0;
    std::vector<double> axis(3);
    for (unsigned r = 0; r < 3; ++r)
    {
      axis[r] = flip[r] * sign * m->GetElement(r, a) + 0.0; // + 0.0: no "-0" in headers
    }
    io->SetDimensions(a, static_cast<unsigned>(dims[a]));
    io->SetSpacing(a, std::abs(spacing[a]));
    io->SetOrigin(a, flip[a] * first[a] + 0.0);
    io->SetDirection(a, axis);
    region.SetIndex(a, 0);
    region.SetSize(a, static_cast<std::size_t>(dims[a]));
  }
  io->SetPixelType(itk::IOPixelEnum::SCALAR);
  io->SetComponentType(type);
  io->SetNumberOfComponents(1);
  // NIfTI compresses by file name (.nii.gz); NRRD and MetaImage by this flag (Slicer's default).
  io->SetUseCompression(format != Format::Nifti);
  io->SetFileName(file);
  io->SetIORegion(region);
  try
  {
    io->Write(scalars->GetVoidPointer(0));
  }
  catch (const itk::ExceptionObject& e)
  {
    return fail(error, itk_message(e));
  }
  return true;
}

// Writes the ITK formats in a fresh hidden folder beside `path`, under the final file names, and
// moves the results into place. write_file_atomically's "path.tmp-N" name does not fit here:
// ITK's NIfTI writer compresses by the name's ".gz" and refuses names without .nii/.hdr, and the
// detached headers (.nhdr, .mhd) record their data file by a name derived from the header's.
bool write_staged(const std::string& path,
  const std::function<bool(const std::string& stagedPath, std::string* error)>& write,
  std::string* error)
{
  static std::atomic<unsigned> counter{ 0 };
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path stage = folder /
    ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
      std::to_string(counter++));
  std::error_code ec;
  if (!fs::create_directory(stage, ec))
  {
    return fail(error, path + ": cannot create a temporary folder in " + folder.string() + " (" +
        (ec ? ec.message() : std::string("it already exists")) + ")");
  }
  std::string message;
  bool ok = false;
  try
  {
    ok = write((stage / target.filename()).string(), &message);
    if (ok)
    {
      // Data files first, the header (the file the user named) last: a reader that sees the
      // header then finds its data complete.
      std::vector<fs::path> staged;
      for (const fs::directory_entry& entry : fs::directory_iterator(stage))
      {
        if (entry.path().filename() != target.filename())
        {
          staged.push_back(entry.path());
        }
      }
      staged.push_back(stage / target.filename());
      std::vector<fs::path> created; // moved into place where no file was: undone on failure
      for (const fs::path& file : staged)
      {
        const fs::path destination = folder / file.filename();
        const bool existed = fs::exists(destination, ec);
        fs::rename(file, destination, ec);
        if (ec)
        {
          ok = false;
          message =
            "cannot move " + file.filename().string() + " into place (" + ec.message() + ")";
          for (const fs::path& undo : created)
          {
            fs::remove(undo, ec);
          }
          break;
        }
        if (!existed)
        {
          created.push_back(destination);
        }
      }
    }
  }
  catch (const std::exception& e)
  {
    ok = false;
    message = e.what();
  }
  fs::remove_all(stage, ec);
  if (!ok)
  {
    return fail(error, path + ": " + (message.empty() ? "write failed" : message));
  }
  return true;
}

} // namespace

std::string intensity_volume_extensions()
{
  return ".nrrd, .nhdr, .nii, .nii.gz, .mha, .mhd, .vti";
}

vtkSmartPointer<vtkImageData> read_intensity_volume(const std::string& path, std::string* error)
{
  const Format format = format_of(path);
  if (format == Format::Unknown)
  {
    fail(error, path + ": unsupported intensity volume format (known extensions: " +
        intensity_volume_extensions() + ")");
    return nullptr;
  }
  if (!check_readable(path, error))
  {
    return nullptr;
  }
  try
  {
    return format == Format::Vti ? read_vti(path, error) : read_itk(path, format, error);
  }
  catch (const itk::ExceptionObject& e)
  {
    fail(error, path + ": " + itk_message(e));
  }
  catch (const std::exception& e) // bad_alloc on a header claiming a huge image
  {
    fail(error, path + ": " + e.what());
  }
  return nullptr;
}

bool write_intensity_volume(vtkImageData* image, const std::string& path, std::string* error)
{
  const Format format = format_of(path);
  if (format == Format::Unknown)
  {
    return fail(error, path + ": unsupported intensity volume format (known extensions: " +
        intensity_volume_extensions() + ")");
  }
  if (!image)
  {
    return fail(error, path + ": no image to write");
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  int dims[3];
  image->GetDimensions(dims);
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    return fail(error, path + ": the image has no point scalars");
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    return fail(error, path + ": the image has " +
        std::to_string(scalars->GetNumberOfComponents()) +
        " components per voxel; an intensity volume has one");
  }
  if (static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2] != scalars->GetNumberOfTuples())
  {
    return fail(error, path + ": the image's extent does not match its scalars");
  }
  if (format == Format::Vti)
  {
    return write_file_atomically(path,
      [&](const std::string& temporary, std::string* message) {
        MessageCatcher catcher;
        vtkNew<vtkXMLImageDataWriter> writer;
        catcher.observe(writer);
        catcher.observe(writer->GetExecutive());
        writer->SetFileName(temporary.c_str());
        writer->SetInputData(image);
        const int ok = writer->Write();
        if (!ok || !catcher.Errors.empty())
        {
          *message = path + ": " + (catcher.Errors.empty() ? "write failed" : catcher.Errors);
          return false;
        }
        return true;
      },
      error);
  }
  return write_staged(path,
    [&](const std::string& staged, std::string* message) {
      return write_itk(image, scalars, format, staged, message);
    },
    error);
}

std::function<double(const std::array<double, 3>&)> read_intensity_sampler(
  const std::string& path, std::string* error)
{
  vtkSmartPointer<vtkImageData> image = read_intensity_volume(path, error);
  auto volume = std::make_shared<NormalisedVolume>();
  if (!image || !normalised_volume(image, *volume, error))
  {
    return {};
  }
  return volume_sampler(volume);
}

} // namespace tcr
