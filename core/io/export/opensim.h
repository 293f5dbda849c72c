// SPDX-License-Identifier: GPL-3.0-or-later
// The skeleton for OpenSim (docs/exports.md says what was checked against opensim-core):
//   - segment orientations as an OpenSense orientations table (.sto, DataType=Quaternion): one
//     column per segment named <body>_imu (femur_l_imu, femur_r_imu, tibia_l_imu, tibia_r_imu,
//     the bodies of Rajagopal 2015 and gait2392), each cell "w,x,y,z";
//   - joint angles as a motion file (.mot) with the coordinate names of Rajagopal 2015.
// Both are in OpenSim's ground frame: X forward, Y up, Z to the right. Ours is X right, Y forward,
// Z up, so (x, y, z)_opensim = (y, z, x)_ours, a proper rotation (a cyclic permutation).
#pragma once

#include "core/gait/result.h"

#include <Eigen/Geometry>

#include <ostream>

namespace gt::io {

// Ours to OpenSim's ground frame, for vectors and rotations.
Eigen::Vector3d toOpenSimFrame(const Eigen::Vector3d& ours);
Eigen::Quaterniond toOpenSimFrame(const Eigen::Quaterniond& ours);

// Each segment's rotation from standing, as the orientation of a virtual IMU that is aligned
// with the ground frame in the standing posture: the first row (standing) is the identity, so
// OpenSense's IMU placer calibrates on it with the model in its default pose, with
// sensor_to_opensim_rotations 0 0 0 and no heading correction (Y forward is already +X).
void writeOrientationsSto(const gt::AnalysisResult& result, std::ostream& out);

// Coordinates, in degrees: pelvis_rotation (walking direction, about the vertical), pelvis_tx
// and pelvis_tz (the hip midpoint on the ground plane, m), and per side hip_flexion (thigh
// sagittal angle), hip_adduction (minus the thigh's frontal abduction) and knee_angle (knee
// flexion, positive in flexion as in Rajagopal 2015). The pelvis is not measured: hip angles are
// relative to an upright pelvis facing the walking direction.
void writeJointAnglesMot(const gt::AnalysisResult& result, std::ostream& out);

} // namespace gt::io
