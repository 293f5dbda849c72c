// SPDX-License-Identifier: GPL-3.0-or-later
// Qt3D building blocks of the skeleton view, placed in the gait's global frame (X right, Y
// forward, Z up). They convert to Qt3D's Y-up convention themselves (toQt3d), so that Qt3D's
// camera controllers, which orbit about Y, orbit about the vertical.
#pragma once

#include <QColor>
#include <QQuaternion>
#include <QVector3D>
#include <QVector>

namespace Qt3DCore {
class QBuffer;
class QEntity;
class QTransform;
} // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
class QMaterial;
} // namespace Qt3DRender
namespace Qt3DExtras {
class QCuboidMesh;
class QCylinderMesh;
class QSphereMesh;
} // namespace Qt3DExtras

namespace gt::ui::scene3d {

// The gait's global frame to Qt3D's (Y up): (x, y, z) -> (x, z, -y).
QVector3D toQt3d(const QVector3D& gaitM);
QQuaternion worldRotation();

// Opaque and lit, or translucent and lit; shared by every entity of that look.
Qt3DRender::QMaterial* shadedMaterial(const QColor& colour, Qt3DCore::QEntity* owner);
Qt3DRender::QMaterial* translucentMaterial(const QColor& colour, float alpha, Qt3DCore::QEntity* owner);
// Lines draw in their own colour whatever the light.
Qt3DRender::QMaterial* flatMaterial(const QColor& colour, Qt3DCore::QEntity* owner);
void setTranslucentAlpha(Qt3DRender::QMaterial* material, float alpha);

struct SharedMeshes {
  explicit SharedMeshes(Qt3DCore::QEntity* owner);
  Qt3DExtras::QCylinderMesh* cylinder; // radius 1, length 1, along Y
  Qt3DExtras::QSphereMesh* sphere;     // radius 1
  Qt3DExtras::QCuboidMesh* cube;       // edge 1
};

// A segment: a cylinder of `radiusM` from a to b.
class Rod {
public:
  Rod(Qt3DCore::QEntity* parent, const SharedMeshes& meshes, Qt3DRender::QMaterial* material, float radiusM);
  void place(const QVector3D& aM, const QVector3D& bM);
  void setVisible(bool visible);

private:
  Qt3DCore::QEntity* entity_;
  Qt3DCore::QTransform* transform_;
  float radiusM_;
};

// A joint: a sphere.
class Ball {
public:
  Ball(Qt3DCore::QEntity* parent, const SharedMeshes& meshes, Qt3DRender::QMaterial* material, float radiusM);
  void place(const QVector3D& centreM);
  void setVisible(bool visible);

private:
  Qt3DCore::QEntity* entity_;
  Qt3DCore::QTransform* transform_;
};

// A box of the given size (x across, y along, z up in its own frame), turned and moved.
class Block {
public:
  Block(Qt3DCore::QEntity* parent, const SharedMeshes& meshes, Qt3DRender::QMaterial* material, const QVector3D& sizeM);
  void place(const QVector3D& centreM, const QQuaternion& rotation);
  void setVisible(bool visible);

private:
  Qt3DCore::QEntity* entity_;
  Qt3DCore::QTransform* transform_;
};

// Line segments (pairs of points) or one polyline, in a flat colour.
class LineSet {
public:
  LineSet(Qt3DCore::QEntity* parent, const QColor& colour, bool strip);
  void setPoints(const QVector<QVector3D>& pointsM);
  void setVisible(bool visible);

private:
  Qt3DCore::QEntity* entity_;
  Qt3DCore::QBuffer* buffer_;
  Qt3DRender::QGeometryRenderer* renderer_;
};

// Flat triangles facing up (footprints); only the first `count` triangles are drawn, so that the
// set can be built once and revealed as the playhead moves.
class TriangleSet {
public:
  TriangleSet(Qt3DCore::QEntity* parent, Qt3DRender::QMaterial* material);
  void setTriangles(const QVector<QVector3D>& cornersM); // three corners per triangle
  void setVisibleTriangles(int count);
  int triangleCount() const { return triangles_; }
  void setVisible(bool visible);

private:
  Qt3DCore::QEntity* entity_;
  Qt3DCore::QBuffer* buffer_;
  Qt3DRender::QGeometryRenderer* renderer_;
  int triangles_ = 0;
};

} // namespace gt::ui::scene3d
