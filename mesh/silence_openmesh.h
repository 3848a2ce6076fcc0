#pragma once
namespace texmap {
// Turns off OpenMesh's own logging (omlog, omout, omerr): the library reports through Diagnostics instead.
void silence_openmesh();
}  // namespace texmap
