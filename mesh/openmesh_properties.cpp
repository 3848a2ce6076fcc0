// OpenMesh's property vectors of the mesh's point, normal, texture-coordinate and colour types, instantiated here
// only (mesh.h declares them extern). PropertyT<T>::push_back appends T(), and OpenMesh's VectorT() leaves its
// elements uninitialized on purpose (a new element is assigned before it is read); GCC 12 reports the copy as
// maybe-uninitialized inside libstdc++'s allocator, which a pragma around an include does not reach. Off for this
// file alone, where the instantiation is the whole content.
// (GCC only: clang has no such warning and would report the unknown group.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "mesh.h"

template class OpenMesh::PropertyT<OpenMesh::Vec3d>;
template class OpenMesh::PropertyT<OpenMesh::Vec2d>;
template class OpenMesh::PropertyT<OpenMesh::Vec4uc>;
