// The STL module (undex_stl.so, stl_module.h): VTK does the work. Built as a module of its
// own and loaded by geometry/closed_surface.cpp when a case has an "stl" region.
#include <vtkFeatureEdges.h>
#include <vtkImplicitPolyDataDistance.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

#include "geometry/stl_module/stl_module.h"

struct UndexStlMesh {
  vtkSmartPointer<vtkPolyData> mesh;
  vtkNew<vtkImplicitPolyDataDistance> distance;
};

namespace {

/// The mesh of `path`, triangulated, checked closed, oriented outward; throws
/// std::runtime_error with the reason. The caller has checked that the file can be opened
/// (VTK reports a missing file only on its own error stream).
UndexStlMesh* readMesh(const std::string& path, double& volume, double bounds[6], std::size_t& count) {
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(path.c_str());
  reader->MergingOn();  // shared vertices, so that edges can be counted
  reader->Update();
  if (reader->GetErrorCode() != 0 || reader->GetOutput()->GetNumberOfCells() == 0)
    throw std::runtime_error(path + " holds no triangles (not an STL file?)");
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(reader->GetOutputPort());
  triangles->Update();

  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputConnection(triangles->GetOutputPort());
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  if (const auto open = edges->GetOutput()->GetNumberOfCells(); open > 0)
    throw std::runtime_error(path + " is not a closed surface: " + std::to_string(open) +
                             " edges belong to one triangle or to more than two, so its inside is undefined");

  // One orientation for all triangles, pointing out (the sign of the distance needs it).
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(triangles->GetOutputPort());
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn();
  normals->SplittingOff();
  normals->ComputeCellNormalsOn();
  normals->Update();

  auto* m = new UndexStlMesh;
  m->mesh = normals->GetOutput();
  m->distance->SetInput(m->mesh);
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(m->mesh);
  mass->Update();
  volume = mass->GetVolume();
  m->mesh->GetBounds(bounds);
  count = static_cast<std::size_t>(m->mesh->GetNumberOfCells());
  if (!(volume > 0.0)) {
    delete m;
    throw std::runtime_error(path + " encloses no volume");
  }
  return m;
}

int read(const char* path, UndexStlMesh** mesh, double* volume, double bounds[6], std::size_t* triangles,
         char* message, std::size_t size) {
  *mesh = nullptr;
  auto say = [&](const char* what) {
    if (size == 0) return;
    const std::size_t n = std::min(std::strlen(what), size - 1);
    std::memcpy(message, what, n);
    message[n] = '\0';
  };
  try {
    *mesh = readMesh(path, *volume, bounds, *triangles);
    return UNDEX_STL_OK;
  } catch (const std::bad_alloc&) {
    say("out of memory");
    return UNDEX_STL_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    say(e.what());
    return UNDEX_STL_ERROR;
  }
}

double signedDistance(const UndexStlMesh* mesh, const double x[3]) {
  double p[3] = {x[0], x[1], x[2]};
  return mesh->distance->EvaluateFunction(p);
}

void destroy(UndexStlMesh* mesh) { delete mesh; }

constexpr UndexStlModule kModule{UNDEX_STL_MODULE_VERSION, &read, &signedDistance, &destroy};

}  // namespace

extern "C" __attribute__((visibility("default"))) const UndexStlModule* undex_stl_module(void) { return &kModule; }
