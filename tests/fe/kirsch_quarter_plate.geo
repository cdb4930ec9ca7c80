// Quarter of Kirsch's plate with a hole (tests/fe/stress_focused_mesh_test.cc): the square
// [0, R]² less the hole of radius a at the origin, gmsh's built-in kernel, 2-D.
// Physical curves: x0 (1, x = 0), y0 (2, y = 0), right (3, x = R), top (4, y = R), hole (5).
If (!Exists(mesh_size)) mesh_size = 0.1; EndIf
If (!Exists(hole_radius)) hole_radius = 0.4; EndIf
If (!Exists(half_width)) half_width = 1.0; EndIf
a = hole_radius; R = half_width;

Point(1) = {0, 0, 0};
Point(2) = {a, 0, 0};
Point(3) = {R, 0, 0};
Point(4) = {R, R, 0};
Point(5) = {0, R, 0};
Point(6) = {0, a, 0};
Line(1) = {2, 3};
Line(2) = {3, 4};
Line(3) = {4, 5};
Line(4) = {5, 6};
Circle(5) = {6, 1, 2};
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};

Physical Curve("x0", 1) = {4};
Physical Curve("y0", 2) = {1};
Physical Curve("right", 3) = {2};
Physical Curve("top", 4) = {3};
Physical Curve("hole", 5) = {5};
Physical Surface("plate", 1) = {1};

Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeMax = mesh_size;
Mesh.ElementOrder = 1;
