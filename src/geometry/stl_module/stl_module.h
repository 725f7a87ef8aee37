/* The interface of the STL module (undex_stl.so): VTK's reader, orientation, signed
   distance and volume behind plain C functions, so that VTK is loaded (dlopen) only by a
   run that has an "stl" region, not by every undex process (VTK's libraries alone take
   about 18 MB of resident memory). geometry/closed_surface.cpp loads it. */
#ifndef UNDEX_STL_MODULE_H
#define UNDEX_STL_MODULE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Bumped when the table below changes: the loader refuses a module of another version. */
#define UNDEX_STL_MODULE_VERSION 1

typedef struct UndexStlMesh UndexStlMesh; /* an oriented, closed triangle mesh (opaque) */

enum UndexStlStatus { UNDEX_STL_OK = 0, UNDEX_STL_ERROR = 1, UNDEX_STL_OUT_OF_MEMORY = 2 };

typedef struct UndexStlModule {
  int version; /* UNDEX_STL_MODULE_VERSION */
  /* Reads and checks the STL file `path`: *mesh, *volume [m³], bounds (xmin, xmax, ymin,
     ymax, zmin, zmax) [m] and *triangles on UNDEX_STL_OK; otherwise the reason in
     message[0..size) (NUL-terminated) and *mesh null. */
  int (*read)(const char* path, UndexStlMesh** mesh, double* volume, double bounds[6], size_t* triangles,
              char* message, size_t size);
  /* Distance to the nearest triangle, negative inside [m]. Not thread-safe per mesh. */
  double (*signed_distance)(const UndexStlMesh* mesh, const double x[3]);
  void (*destroy)(UndexStlMesh* mesh);
} UndexStlModule;

/* The module's one exported symbol. */
const UndexStlModule* undex_stl_module(void);
#define UNDEX_STL_MODULE_SYMBOL "undex_stl_module"

#ifdef __cplusplus
}
#endif

#endif
