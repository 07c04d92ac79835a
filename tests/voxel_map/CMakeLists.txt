# libs/voxel_map: the OcTree behind VoxelMap and the .bt check.
foreach(unit voxel_map bt_check)
  fsnav_test(voxel_map ${unit} LIBS fsnav_voxel_map)
endforeach()
