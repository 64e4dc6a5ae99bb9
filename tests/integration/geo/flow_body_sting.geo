// The Flow FMU's default body (fmu_flow/resources/flow_cfd_body.geo: d = 10.641 mm, 3-calibre
// conical nose, the box far field) with the cylinder running on through the downstream face of
// the box, as on a wind-tunnel sting: no base, so no base wake keeps the residual up, and the
// steady and unsteady sub-iterations converge. Tetrahedra; mesh axes as the Flow FMU expects
// them (nose at the origin, x aft, z up); `s` scales every cell size.
SetFactory("OpenCASCADE");
If (!Exists(s)) s = 1.0; EndIf
D = 0.010641; Ln = 3 * D; L = 10 * D; Xout = 1.2 * L;
Cone(1) = {0, 0, 0, Ln, 0, 0, 0, D / 2};
Cylinder(2) = {Ln, 0, 0, Xout + 0.1 * L - Ln, 0, 0, D / 2};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Box(4) = {-0.4 * L, -0.6 * L, -0.6 * L, Xout + 0.4 * L, 1.2 * L, 1.2 * L};
BooleanDifference(5) = { Volume{4}; Delete; }{ Volume{3}; Delete; };
Physical Volume("fluid") = {5};
eps = 1e-4;
box() = Surface In BoundingBox{-0.4 * L - eps, -0.6 * L - eps, -0.6 * L - eps,
                               Xout + eps, 0.6 * L + eps, 0.6 * L + eps};
wall() = Surface In BoundingBox{-eps, -D / 2 - eps, -D / 2 - eps, Xout + eps, D / 2 + eps, D / 2 + eps};
box() -= wall();
Physical Surface("farfield") = {box()};
Physical Surface("wall") = {wall()};
Field[1] = Distance; Field[1].SurfacesList = {wall()};
Field[2] = MathEval; Field[2].F = Sprintf("%g * (%g + 0.35 * F1)", s, 0.3 * D);
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm3D = 1;  // Delaunay: the same mesh on every run (HXT is not)
