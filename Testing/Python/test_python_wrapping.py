"""The filters from plain python3 with Debian's VTK: read, arrange, write, read back."""
import json
import os
import sys
import tempfile

import toporecon  # noqa: E402  (PYTHONPATH points at the build tree)

EXAMPLES = os.environ["TOPORECON_EXAMPLES"]


def check(condition, message):
    if not condition:
        print("FAILED: " + message)
        sys.exit(1)


def main():
    reader = toporecon.vtkCrossSectionReader()
    reader.SetFileName(os.path.join(EXAMPLES, "torus-orthogonal.contour"))
    reader.Update()
    curves = reader.GetOutput()
    check(curves.GetNumberOfCells() == 6, "torus-orthogonal has 6 curves, got %d" % curves.GetNumberOfCells())
    check(curves.GetCellData().GetArray("PlaneId") is not None, "PlaneId array missing")

    arrangement = toporecon.vtkCrossSectionArrangement()
    arrangement.SetInputConnection(reader.GetOutputPort())
    arrangement.Update()
    check(arrangement.GetOutput().GetNumberOfCells() > 0, "arrangement output is empty")

    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "curves.vtp")
        writer = toporecon.vtkCrossSectionWriter()
        writer.SetFileName(path)
        writer.SetInputConnection(reader.GetOutputPort())
        check(writer.Write() == 1, "writing %s failed" % path)
        again = toporecon.vtkCrossSectionReader()
        again.SetFileName(path)
        again.Update()
        check(again.GetOutput().GetNumberOfPoints() == curves.GetNumberOfPoints(), "round trip changed the points")

    surface = toporecon.vtkTopologyConstrainedReconstruction()
    surface.SetInputConnection(reader.GetOutputPort())
    surface.SetTargetGenus(1)
    check(surface.GetLevelInset() == 0.25, "LevelInset default 0.25 expected")
    surface.SetLevelInset(0.5)
    check(surface.GetLevelInset() == 0.5, "LevelInset is not wrapped")
    surface.Update()
    check(surface.GetAchievedGenus() == 1, "genus 1 expected, got %d: %s" % (surface.GetAchievedGenus(), surface.GetLastError()))
    check(surface.GetOutput().GetNumberOfPolys() > 1000, "the surface is too small")
    check(surface.GetCurveSmoothing() == 0.0, "CurveSmoothing default 0 expected")
    surface.SetCurveSmoothing(1.0)
    surface.Update()
    check(surface.GetAchievedGenus() == 1, "genus 1 expected on smoothed curves: %s" % surface.GetLastError())
    report = json.loads(surface.GetReport())
    check(report["curveSmoothing"]["width"] == 1.0 and report["curveSmoothing"]["curvesSmoothed"] > 0,
          "CurveSmoothing did not reach the validation: %s" % report["curveSmoothing"])

    bad = toporecon.vtkCrossSectionReader()
    bad.SetFileName(os.path.join(EXAMPLES, "no-such-file.contour"))
    bad.GlobalWarningDisplayOff()
    bad.Update()
    check(bad.GetOutput().GetNumberOfCells() == 0 and bad.GetLastError() != "", "a missing file must fail")
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
