// angle_sky.inc — a calibration sky for the image tests: each ray's angle from a direction A
// and its azimuth around A, rendered by POV-Ray itself, so a test reads every pixel's angle
// for any camera without a camera model of its own.
//   Angle_Sky(A, Azimuth)  R = the angle from A, deg / 180; with Azimuth, G = the azimuth
//                          around A from up, (deg + 180) / 360, positive towards A x up
#macro Angle_Sky(A, Azimuth)
  // R: the angle of each direction from A, / 180 deg; G: its azimuth around A from up
  #local Ax = A.x; #local Ay = A.y; #local Az = A.z;
  #local U = vnormalize(y - vdot(y, A) * A); #local V = vcross(A, U);
  #local Ux = U.x; #local Uy = U.y; #local Uz = U.z; #local Vx = V.x; #local Vy = V.y; #local Vz = V.z;
  sky_sphere { pigment { average pigment_map {
    [1 function { min(0.9999999, acos(max(-1, min(1, (Ax * x + Ay * y + Az * z) / sqrt(x * x + y * y + z * z)))) / pi) }
       color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    #if (Azimuth)
    [1 function { min(0.9999999, (atan2(Vx * x + Vy * y + Vz * z, Ux * x + Uy * y + Uz * z) / pi + 1) / 2) }
       color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    #else
    [1 rgb 0]
    #end
    [1 rgb 0] } } }
#end
