/**
 * @class   vtkRandomWalkIndicator
 * @brief   random-walk indicator function of a cell's tetrahedral mesh (paper Sec. 4.1)
 *
 * For every vertex of a tetrahedral mesh, the probability that a random walker starting there
 * first reaches a seed labelled 1 rather than one labelled 0 (Eq. 1). Walkers step along mesh
 * edges with weights w_ij = exp(-Beta (I_i - I_j)^2) (Eq. 2), where I is an optional intensity
 * volume sampled at the vertices; without a volume, or with Beta = 0, the weights are uniform
 * and the result is the discrete harmonic function of the seeds. Linearly interpolated over
 * the tetrahedra, the probabilities are the indicator function whose level sets give the tiles.
 *
 * Input port 0: a vtkUnstructuredGrid of tetrahedra (VTK_TETRA only) with the point-data
 * integer array "SeedLabel": 1 (seed inside, or on a section curve), 0 (seed outside), -1 (an
 * unknown to solve for). The exploration makes every cell-boundary vertex a seed.
 * Input port 1 (optional): a vtkImageData intensity volume in world coordinates (origin,
 * spacing and direction matrix honoured), normalised to [0, 1] by its scalar range before the
 * weights are computed, so that one Beta means the same in every cell.
 *
 * Output: a shallow copy of the mesh with the point-data double array "Probability" in [0, 1]
 * (seeds keep their label) and, when a volume is given, "Intensity" (the normalised samples).
 *
 * The system is solved by sparse Cholesky (Eigen SimplicialLDLT); a relative residual above
 * ResidualTolerance is an error.
 *
 * @warning An unknown vertex not connected to any seed has no probability: that is an error.
 *
 * @sa vtkCrossSectionArrangement vtkTopologySelector
 */
#ifndef vtkRandomWalkIndicator_h
#define vtkRandomWalkIndicator_h

#include "vtkTopoReconLogicModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class VTKTOPORECONLOGIC_EXPORT vtkRandomWalkIndicator : public vtkUnstructuredGridAlgorithm
{
public:
  ///@{
  /// Standard methods for instantiation, type information and printing.
  static vtkRandomWalkIndicator* New();
  vtkTypeMacro(vtkRandomWalkIndicator, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  /// Names of the arrays read and written.
  static constexpr const char* SeedLabelArrayName = "SeedLabel";
  static constexpr const char* ProbabilityArrayName = "Probability";
  static constexpr const char* IntensityArrayName = "Intensity";

  ///@{
  /**
   * Beta of Eq. 2: how strongly intensity differences (normalised to [0, 1]) hold the walker
   * back. 0 gives uniform weights. Default 0; useful values for CT/MRI lie around 10 to 1000.
   */
  vtkSetClampMacro(Beta, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Beta, double);
  ///@}

  ///@{
  /// Largest accepted relative residual of the linear solve. Default 1e-8.
  vtkSetClampMacro(ResidualTolerance, double, 0.0, 1.0);
  vtkGetMacro(ResidualTolerance, double);
  ///@}

  /// The intensity volume (input port 1); nullptr removes it.
  void SetIntensityData(vtkDataObject* image);
  void SetIntensityConnection(vtkAlgorithmOutput* output);

protected:
  vtkRandomWalkIndicator();
  ~vtkRandomWalkIndicator() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double Beta = 0.0;
  double ResidualTolerance = 1e-8;

private:
  vtkRandomWalkIndicator(const vtkRandomWalkIndicator&) = delete;
  void operator=(const vtkRandomWalkIndicator&) = delete;
};

#endif
