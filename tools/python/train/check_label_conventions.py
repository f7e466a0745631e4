"""labels.py's yaw conventions against the released formulas, written here in vector form.

  /usr/bin/python3 check_label_conventions.py

The released code turns a world yaw into the camera with the azimuth of the camera's forward axis, yaw_co = yaw_wo -
atan2(f_y, f_x), f the third column of R_wc. Here the same angle is measured directly: the object's x axis d = (cos
yaw_wo, sin yaw_wo, 0) against the camera's horizontal forward direction h (f with its z dropped, normalised) and its
left l = z x h, yaw_co = atan2(d.l, d.h). For a level camera that is also atan2(-d_c.x, d_c.z) in the camera frame.
The allocentric target is yaw_co minus the viewing ray's angle measured the same way (0 straight ahead, negative to
the right). Poses: several headings, pitches down and up, and rolled cameras.
"""
import math

import numpy as np

import labels as L


def rotation(heading, pitch, roll):
    """R_wc of a camera (x right, y down, z forward) looking along `heading` in the world xy plane, tilted up by
    `pitch` and rolled by `roll` about its own forward axis."""
    fwd = np.array([math.cos(heading) * math.cos(pitch), math.sin(heading) * math.cos(pitch), math.sin(pitch)])
    right = np.cross(fwd, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    down = np.cross(fwd, right)
    c, s = math.cos(roll), math.sin(roll)
    right, down = c * right + s * down, -s * right + c * down
    return np.column_stack([right, down, fwd])


def vector_yaw_co(r_wc, yaw_wo):
    h = np.array([r_wc[0, 2], r_wc[1, 2], 0.0])
    h /= np.linalg.norm(h)
    left = np.cross([0.0, 0.0, 1.0], h)
    d = np.array([math.cos(yaw_wo), math.sin(yaw_wo), 0.0])
    return math.atan2(d @ left, d @ h)


def same_angle(a, b, period=2 * math.pi):
    return abs(math.remainder(a - b, period)) < 1e-9


def main():
    checked = 0
    for heading in (0.0, 0.7, 2.5, -1.9):
        for pitch in (0.0, -0.5, 0.3):
            for roll in (0.0, 0.2, -0.4):
                t_wc = np.eye(4)
                t_wc[:3, :3] = rotation(heading, pitch, roll)
                for yaw_wo in (0.0, 0.4, 1.6, -2.8):
                    yaw_co = yaw_wo - L.camera_azimuth(t_wc)
                    assert same_angle(yaw_co, vector_yaw_co(t_wc[:3, :3], yaw_wo)), (heading, pitch, roll, yaw_wo)
                    if pitch == 0.0 and roll == 0.0:
                        d_c = t_wc[:3, :3].T @ np.array([math.cos(yaw_wo), math.sin(yaw_wo), 0.0])
                        assert same_angle(yaw_co, math.atan2(-d_c[0], d_c[2]))
                    checked += 1
    # A camera looking straight up (identity R_wc: forward is world +z) has no heading: atan2(0, 0) = 0, as released.
    assert L.camera_azimuth(np.eye(4)) == 0.0
    # The viewing ray: straight ahead 0, to the right (x > 0) -pi/4 at 45 degrees, to the left +pi/4.
    assert same_angle(L.ray_angle([0.0, 0.3, 2.0]), 0.0)
    assert same_angle(L.ray_angle([1.0, 0.0, 1.0]), -math.pi / 4)
    assert same_angle(L.ray_angle([-1.0, 0.0, 1.0]), math.pi / 4)
    assert same_angle(L.allocentric(0.3, [0.0, 0.0, 3.0]), 0.3)
    assert same_angle(L.allocentric(0.3, [1.0, 0.0, 1.0]), 0.3 + math.pi / 4)
    print(f"{checked} yaws: labels.py turns world yaws into the camera with the released forward-axis azimuth")


if __name__ == "__main__":
    main()
