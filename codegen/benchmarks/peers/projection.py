"""The OpenCV camera model, written once for both peers' declarations and the mpmath reference:
`p` a point in the camera frame, `camera` = (f_x, f_y, c_x, c_y, k₁, k₂, k₃, p₁, p₂), `vector`
the caller's constructor of a 2-vector."""


def opencv_project(p, camera, vector):
    x, y = p[0] / p[2], p[1] / p[2]
    fx, fy, cx, cy, k1, k2, k3, p1, p2 = [camera[i] for i in range(9)]
    r2 = x * x + y * y
    radial = 1 + k1 * r2 + k2 * (r2 * r2) + k3 * (r2 * r2 * r2)
    xd = radial * x + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
    yd = radial * y + 2 * p1 * (r2 + 2 * y * y) + p2 * x * y
    return vector(xd * fx + cx, yd * fy + cy)
