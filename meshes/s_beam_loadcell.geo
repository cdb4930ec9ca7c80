// S-beam load cell, parametric (gmsh 4.8, OpenCASCADE kernel). SI units (m).
//
// Outer block: width W along x, thickness T along y, height H along z (the load axis).
// Two slots through the thickness, cut from opposite sides, leave the S-shaped load path:
// top block -> +x wall -> sensing beam -> -x wall -> bottom block. The slot roots are rounded
// with radius fillet_radius (fillet_radius = slot_height/2 is a full round end). Tapped holes
// on the load axis, from the top and bottom faces, are the load-introduction surfaces: their
// cylindrical walls carry the threads.
//
// Physical groups: volume "solid" (1); surfaces "bottom_load" (1, bolted to the platform),
// "top_load" (2, bolted to the jig). Untagged boundary faces are free (boundary id 0).
//
// Every parameter can be overridden: gmsh -setnumber NAME VALUE, or the .prm of the scene
// (the pattern below, rather than DefineNumber, is what makes -setnumber work in gmsh 4.8).

SetFactory("OpenCASCADE");

If (!Exists(width))          width = 0.0508;      EndIf  // W (x)
If (!Exists(thickness))      thickness = 0.0127;  EndIf  // T (y)
If (!Exists(height))         height = 0.0762;     EndIf  // H (z, load axis)
If (!Exists(slot_height))    slot_height = 0.004; EndIf  // s
If (!Exists(beam_depth))     beam_depth = 0.024;  EndIf  // d, sensing beam between the slots
If (!Exists(wall_width))     wall_width = 0.019;  EndIf  // the S's vertical walls
If (!Exists(fillet_radius))  fillet_radius = 0.0015; EndIf
If (!Exists(hole_radius))    hole_radius = 0.003; EndIf  // M6 tapped hole, nominal radius
If (!Exists(hole_depth))     hole_depth = 0.012;  EndIf
If (!Exists(mesh_size))      mesh_size = 0.002;   EndIf  // element size in the bulk
If (!Exists(root_mesh_size)) root_mesh_size = mesh_size / 4; EndIf  // at the slot roots
If (!Exists(hole_mesh_size)) hole_mesh_size = mesh_size / 2; EndIf  // at the tapped holes

W = width; T = thickness; H = height; s = slot_height; d = beam_depth; r = fillet_radius;
end_block = (H - 2 * s - d) / 2;
If (end_block <= hole_depth || r > s / 2 || r <= 0 || wall_width >= W / 2 || d <= 0)
  Error("s_beam_loadcell.geo: inconsistent dimensions (end block %g m, hole depth %g m, fillet %g m, slot %g m)", end_block, hole_depth, r, s);
  Abort;
EndIf

e = 0.25 * W;  // slots run this far past the block so that their outer corners fall outside
z_low  = end_block + s / 2;      // centre of the lower slot
z_high = H - end_block - s / 2;  // centre of the upper slot
x_root_high =  W / 2 - wall_width;  // root of the upper slot, cut from -x
x_root_low  = -W / 2 + wall_width;  // root of the lower slot, cut from +x

Box(1) = {-W / 2, -T / 2, 0, W, T, H};

// Slots through the thickness. Rounded roots: a rounded rectangle in the x-z plane (drawn in
// x-y, rotated about x, extruded along y) when r < s/2; a box ending in a half cylinder for the
// full round end r = s/2 (OpenCASCADE cannot round a rectangle's corners by half its height).
If (r < 0.999 * s / 2)
  Rectangle(10) = {-W / 2 - e, z_high - s / 2, 0, x_root_high + W / 2 + e, s, r};
  Rectangle(11) = {x_root_low, z_low - s / 2, 0, W / 2 + e - x_root_low, s, r};
  Rotate {{1, 0, 0}, {0, 0, 0}, Pi / 2} { Surface{10, 11}; }
  Translate {0, -T / 2 - e, 0} { Surface{10, 11}; }
  slot_high() = Extrude {0, T + 2 * e, 0} { Surface{10}; };
  slot_low()  = Extrude {0, T + 2 * e, 0} { Surface{11}; };
  slot_volumes() = {slot_high(1), slot_low(1)};
Else
  r = s / 2;
  Box(12) = {-W / 2 - e, -T / 2 - e, z_high - s / 2, x_root_high - r + W / 2 + e, T + 2 * e, s};
  Cylinder(13) = {x_root_high - r, -T / 2 - e, z_high, 0, T + 2 * e, 0, r};
  Box(14) = {x_root_low + r, -T / 2 - e, z_low - s / 2, W / 2 + e - x_root_low - r, T + 2 * e, s};
  Cylinder(15) = {x_root_low + r, -T / 2 - e, z_low, 0, T + 2 * e, 0, r};
  slot_volumes() = {12, 13, 14, 15};
EndIf

Cylinder(20) = {0, 0, H - hole_depth, 0, 0, hole_depth + e, hole_radius};
Cylinder(21) = {0, 0, -e, 0, 0, hole_depth + e, hole_radius};

body() = BooleanDifference{ Volume{1}; Delete; }{ Volume{slot_volumes(), 20, 21}; Delete; };

// Load surfaces: the cylindrical walls of the holes (not their flat bottoms).
eps = 1e-6;
top_candidates() = Surface In BoundingBox{-hole_radius - eps, -hole_radius - eps, H - hole_depth - eps,
                                          hole_radius + eps, hole_radius + eps, H + eps};
bottom_candidates() = Surface In BoundingBox{-hole_radius - eps, -hole_radius - eps, -eps,
                                             hole_radius + eps, hole_radius + eps, hole_depth + eps};
top_load() = {};
For i In {0 : #top_candidates() - 1}
  bb() = BoundingBox Surface{top_candidates(i)};
  If (bb(5) - bb(2) > eps) top_load() += top_candidates(i); EndIf
EndFor
bottom_load() = {};
For i In {0 : #bottom_candidates() - 1}
  bb() = BoundingBox Surface{bottom_candidates(i)};
  If (bb(5) - bb(2) > eps) bottom_load() += bottom_candidates(i); EndIf
EndFor

Physical Volume("solid", 1) = body();
Physical Surface("bottom_load", 1) = bottom_load();
Physical Surface("top_load", 2) = top_load();

// Mesh size: fine at the slot roots (the expected hot spots), finer at the holes.
root_high() = Curve In BoundingBox{x_root_high - r - eps, -T / 2 - eps, z_high - s / 2 - eps,
                                   x_root_high + eps, T / 2 + eps, z_high + s / 2 + eps};
root_low()  = Curve In BoundingBox{x_root_low - eps, -T / 2 - eps, z_low - s / 2 - eps,
                                   x_root_low + r + eps, T / 2 + eps, z_low + s / 2 + eps};
holes() = Curve In BoundingBox{-hole_radius - eps, -hole_radius - eps, -eps,
                               hole_radius + eps, hole_radius + eps, H + eps};

Field[1] = Distance;
Field[1].CurvesList = {root_high(), root_low()};
Field[1].NumPointsPerCurve = 40;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = root_mesh_size;
Field[2].SizeMax = mesh_size;
Field[2].DistMin = r;
Field[2].DistMax = 4 * r + 4 * mesh_size;
Field[3] = Distance;
Field[3].CurvesList = {holes()};
Field[3].NumPointsPerCurve = 40;
Field[4] = Threshold;
Field[4].InField = 3;
Field[4].SizeMin = hole_mesh_size;
Field[4].SizeMax = mesh_size;
Field[4].DistMin = hole_radius / 2;
Field[4].DistMax = 2 * hole_radius + 2 * mesh_size;
Field[5] = Min;
Field[5].FieldsList = {2, 4};
Background Field = 5;

Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeMax = mesh_size;
Mesh.ElementOrder = 1;
Mesh.Algorithm3D = 10;  // HXT: fast, parallel Delaunay
