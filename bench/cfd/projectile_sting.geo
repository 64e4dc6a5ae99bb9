// The projectile of projectile.geo in the wind-tunnel configuration: the cylinder goes on at the
// same diameter (a sting) to the outflow face of the box, so there is no base and no base wake.
// Nose at the origin pointing to -x; wall = nose cone + cylinder (body to x = 10, sting beyond).
SetFactory("OpenCASCADE");
If (!Exists(s)) s = 1.24; EndIf  // size scale (about 200k tetrahedra; s = 1.3 gave 174k)
D = 1.0; Ln = 3.0; Xout = 18.0;
Cone(1) = {0, 0, 0, Ln, 0, 0, 0, D / 2};
Cylinder(2) = {Ln, 0, 0, Xout + 1 - Ln, 0, 0, D / 2};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Box(4) = {-4, -5, -5, Xout + 4, 10, 10};
BooleanDifference(5) = { Volume{4}; Delete; }{ Volume{3}; Delete; };
Physical Volume("fluid") = {5};
box() = Surface In BoundingBox{-4.1, -5.1, -5.1, Xout + 0.1, 5.1, 5.1};
wall() = Surface In BoundingBox{-0.1, -0.6, -0.6, Xout + 0.1, 0.6, 0.6};
box() -= wall();
Physical Surface("farfield") = {box()};
Physical Surface("wall") = {wall()};
Field[1] = Distance; Field[1].SurfacesList = {wall()};
Field[2] = MathEval; Field[2].F = Sprintf("%g * (0.06 + 0.12 * F1)", s);
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm3D = 10;
