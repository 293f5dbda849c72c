// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/skeleton_scene.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QPhongAlphaMaterial>
#include <Qt3DExtras/QPhongMaterial>
#include <Qt3DExtras/QSphereMesh>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QMaterial>

#include <QByteArray>

#include <cstring>

namespace gt::ui::scene3d {

namespace {

// Position and normal, interleaved.
constexpr int kFloatsPerVertex = 6;

void addVertexAttributes(Qt3DCore::QGeometry* geometry, Qt3DCore::QBuffer* buffer) {
  const struct {
    QString name;
    uint offsetFloats;
  } attrs[] = {{Qt3DCore::QAttribute::defaultPositionAttributeName(), 0},
               {Qt3DCore::QAttribute::defaultNormalAttributeName(), 3}};
  for (const auto& a : attrs) {
    auto* attr = new Qt3DCore::QAttribute(geometry);
    attr->setName(a.name);
    attr->setAttributeType(Qt3DCore::QAttribute::VertexAttribute);
    attr->setVertexBaseType(Qt3DCore::QAttribute::Float);
    attr->setVertexSize(3);
    attr->setByteStride(kFloatsPerVertex * sizeof(float));
    attr->setByteOffset(a.offsetFloats * sizeof(float));
    attr->setBuffer(buffer);
    attr->setCount(0);
    geometry->addAttribute(attr);
  }
}

QByteArray packVertices(const QVector<QVector3D>& pointsM, const QVector3D& normal) {
  QByteArray bytes(static_cast<qsizetype>(pointsM.size()) * kFloatsPerVertex * static_cast<qsizetype>(sizeof(float)),
                   Qt::Uninitialized);
  float* out = reinterpret_cast<float*>(bytes.data());
  for (const QVector3D& p : pointsM) {
    const QVector3D q = toQt3d(p);
    const QVector3D n = toQt3d(normal);
    const float v[kFloatsPerVertex] = {q.x(), q.y(), q.z(), n.x(), n.y(), n.z()};
    std::memcpy(out, v, sizeof(v));
    out += kFloatsPerVertex;
  }
  return bytes;
}

void setAttributeCounts(Qt3DRender::QGeometryRenderer* r, int count) {
  for (Qt3DCore::QAttribute* a : r->geometry()->attributes()) a->setCount(static_cast<uint>(count));
}

} // namespace

QVector3D toQt3d(const QVector3D& g) { return QVector3D(g.x(), g.z(), -g.y()); }

QQuaternion worldRotation() { return QQuaternion::fromAxisAndAngle(QVector3D(1, 0, 0), -90.0f); }

Qt3DRender::QMaterial* shadedMaterial(const QColor& colour, Qt3DCore::QEntity* owner) {
  auto* m = new Qt3DExtras::QPhongMaterial(owner);
  m->setDiffuse(colour);
  m->setAmbient(colour.darker(300));
  m->setSpecular(QColor(60, 60, 60));
  m->setShininess(40.0f);
  return m;
}

Qt3DRender::QMaterial* translucentMaterial(const QColor& colour, float alpha, Qt3DCore::QEntity* owner) {
  auto* m = new Qt3DExtras::QPhongAlphaMaterial(owner);
  m->setDiffuse(colour);
  m->setAmbient(colour.darker(300));
  m->setSpecular(QColor(20, 20, 20));
  m->setAlpha(alpha);
  return m;
}

Qt3DRender::QMaterial* flatMaterial(const QColor& colour, Qt3DCore::QEntity* owner) {
  // Lit from above like the rest, without highlights: floors and lines keep their colour.
  auto* m = new Qt3DExtras::QPhongMaterial(owner);
  m->setAmbient(colour.darker(110));
  m->setDiffuse(colour);
  m->setSpecular(Qt::black);
  return m;
}

void setTranslucentAlpha(Qt3DRender::QMaterial* material, float alpha) {
  if (auto* m = qobject_cast<Qt3DExtras::QPhongAlphaMaterial*>(material)) m->setAlpha(alpha);
}

SharedMeshes::SharedMeshes(Qt3DCore::QEntity* owner)
    : cylinder(new Qt3DExtras::QCylinderMesh(owner)), sphere(new Qt3DExtras::QSphereMesh(owner)),
      cube(new Qt3DExtras::QCuboidMesh(owner)) {
  cylinder->setRadius(1.0f);
  cylinder->setLength(1.0f);
  cylinder->setRings(2);
  cylinder->setSlices(20);
  sphere->setRadius(1.0f);
  sphere->setRings(12);
  sphere->setSlices(18);
}

Rod::Rod(Qt3DCore::QEntity* parent, const SharedMeshes& meshes, Qt3DRender::QMaterial* material, float radiusM)
    : entity_(new Qt3DCore::QEntity(parent)), transform_(new Qt3DCore::QTransform), radiusM_(radiusM) {
  entity_->addComponent(meshes.cylinder);
  entity_->addComponent(material);
  entity_->addComponent(transform_);
}

void Rod::place(const QVector3D& aM, const QVector3D& bM) {
  const QVector3D a = toQt3d(aM), b = toQt3d(bM);
  const QVector3D d = b - a;
  const float length = d.length();
  transform_->setScale3D(QVector3D(radiusM_, std::max(length, 1e-4f), radiusM_));
  transform_->setRotation(
      QQuaternion::rotationTo(QVector3D(0, 1, 0), length > 1e-6f ? d / length : QVector3D(0, 1, 0)));
  transform_->setTranslation(0.5f * (a + b));
}

void Rod::setVisible(bool visible) { entity_->setEnabled(visible); }

Ball::Ball(Qt3DCore::QEntity* parent, const SharedMeshes& meshes, Qt3DRender::QMaterial* material, float radiusM)
    : entity_(new Qt3DCore::QEntity(parent)), transform_(new Qt3DCore::QTransform) {
  transform_->setScale(radiusM);
  entity_->addComponent(meshes.sphere);
  entity_->addComponent(material);
  entity_->addComponent(transform_);
}

void Ball::place(const QVector3D& centreM) { transform_->setTranslation(toQt3d(centreM)); }

void Ball::setVisible(bool visible) { entity_->setEnabled(visible); }

Block::Block(Qt3DCore::QEntity* parent, const SharedMeshes& meshes, Qt3DRender::QMaterial* material,
             const QVector3D& sizeM)
    : entity_(new Qt3DCore::QEntity(parent)), transform_(new Qt3DCore::QTransform) {
  transform_->setScale3D(QVector3D(sizeM.x(), sizeM.z(), sizeM.y())); // Qt3D's y is up
  entity_->addComponent(meshes.cube);
  entity_->addComponent(material);
  entity_->addComponent(transform_);
}

void Block::setVisible(bool visible) { entity_->setEnabled(visible); }

void Block::place(const QVector3D& centreM, const QQuaternion& rotation) {
  // A rotation in the gait frame, seen in Qt3D's frame.
  const QQuaternion w = worldRotation();
  transform_->setRotation(w * rotation * w.conjugated());
  transform_->setTranslation(toQt3d(centreM));
}

LineSet::LineSet(Qt3DCore::QEntity* parent, const QColor& colour, bool strip)
    : entity_(new Qt3DCore::QEntity(parent)), renderer_(new Qt3DRender::QGeometryRenderer) {
  auto* geometry = new Qt3DCore::QGeometry(entity_);
  buffer_ = new Qt3DCore::QBuffer(geometry);
  addVertexAttributes(geometry, buffer_);
  renderer_->setGeometry(geometry);
  renderer_->setPrimitiveType(strip ? Qt3DRender::QGeometryRenderer::LineStrip : Qt3DRender::QGeometryRenderer::Lines);
  renderer_->setVertexCount(0);
  entity_->addComponent(renderer_);
  entity_->addComponent(flatMaterial(colour, entity_));
  entity_->setEnabled(false);
}

void LineSet::setPoints(const QVector<QVector3D>& pointsM) {
  buffer_->setData(packVertices(pointsM, QVector3D(0, 0, 1)));
  setAttributeCounts(renderer_, static_cast<int>(pointsM.size()));
  renderer_->setVertexCount(static_cast<int>(pointsM.size()));
  entity_->setEnabled(pointsM.size() >= 2);
}

void LineSet::setVisible(bool visible) { entity_->setEnabled(visible && renderer_->vertexCount() >= 2); }

TriangleSet::TriangleSet(Qt3DCore::QEntity* parent, Qt3DRender::QMaterial* material)
    : entity_(new Qt3DCore::QEntity(parent)), renderer_(new Qt3DRender::QGeometryRenderer) {
  auto* geometry = new Qt3DCore::QGeometry(entity_);
  buffer_ = new Qt3DCore::QBuffer(geometry);
  addVertexAttributes(geometry, buffer_);
  renderer_->setGeometry(geometry);
  renderer_->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
  renderer_->setVertexCount(0);
  entity_->addComponent(renderer_);
  entity_->addComponent(material);
  entity_->setEnabled(false);
}

void TriangleSet::setTriangles(const QVector<QVector3D>& cornersM) {
  triangles_ = static_cast<int>(cornersM.size() / 3);
  buffer_->setData(packVertices(cornersM, QVector3D(0, 0, 1)));
  setAttributeCounts(renderer_, triangles_ * 3);
  setVisibleTriangles(0);
}

void TriangleSet::setVisibleTriangles(int count) {
  const int n = std::clamp(count, 0, triangles_);
  if (renderer_->vertexCount() == n * 3 && entity_->isEnabled() == (n > 0)) return;
  renderer_->setVertexCount(n * 3);
  entity_->setEnabled(n > 0);
}

void TriangleSet::setVisible(bool visible) { entity_->setEnabled(visible && renderer_->vertexCount() > 0); }

} // namespace gt::ui::scene3d
