#include "support_contact.h"

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <new>

namespace nidplan::sim {
namespace {

// The hull must stand this far inside the top face's rectangle, and its deepest vertex reach
// no deeper below the face: then the face's normal is the axis of least penetration, which
// the separating axis test would find, and the vertices below the plane are the clipped
// polygon. Closer to an edge the object may tip over it: the general test decides.
constexpr btScalar kEdgeInset = 0.005;  // m
constexpr btScalar kMaxDepth = 0.005;   // m

class SupportContactAlgorithm : public btCollisionAlgorithm {
 public:
  // One manifold for the pair whichever way its contacts are found, made when the pair is, as
  // Bullet's convex algorithm makes its own: the points persist across the ways, and the
  // solver meets the manifolds in version 2's order.
  SupportContactAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                          const btCollisionObjectWrapper* body0,
                          const btCollisionObjectWrapper* body1,
                          btCollisionAlgorithmCreateFunc* fallback)
      : btCollisionAlgorithm(ci), fallback_create_(fallback), manifold_(ci.m_manifold) {
    if (!manifold_ &&
        m_dispatcher->needsCollision(body0->getCollisionObject(), body1->getCollisionObject())) {
      manifold_ =
          m_dispatcher->getNewManifold(body0->getCollisionObject(), body1->getCollisionObject());
      own_manifold_ = true;
    }
  }

  ~SupportContactAlgorithm() override {
    if (fallback_) {
      fallback_->~btCollisionAlgorithm();
      m_dispatcher->freeCollisionAlgorithm(fallback_);
    }
    if (own_manifold_)
      m_dispatcher->releaseManifold(manifold_);
  }

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo& info,
                        btManifoldResult* result) override {
    if (!manifold_)
      return;
    const bool box_first = body0->getCollisionShape()->getShapeType() == BOX_SHAPE_PROXYTYPE;
    const Placement placement = place(body0, body1, box_first);
    if (placement == Placement::Other) {  // the general algorithm, on the same manifold
      if (!fallback_) {
        btCollisionAlgorithmConstructionInfo ci;
        ci.m_dispatcher1 = m_dispatcher;
        ci.m_manifold = manifold_;
        fallback_ = fallback_create_->CreateCollisionAlgorithm(ci, body0, body1);
      }
      fallback_->processCollision(body0, body1, info, result);
    } else if (placement == Placement::OnTop && deepest_ < 0) {
      result->setPersistentManifold(manifold_);
      addFaceContacts(body0, body1, box_first, result);
    }
    // apart, or on top without touching: nothing new, as the separating axis test finds
    result->setPersistentManifold(manifold_);
    if (own_manifold_)
      result->refreshContactPoints();
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;  // no continuous collision detection in nidplan's worlds
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    if (manifold_ && own_manifold_)
      manifolds.push_back(manifold_);
  }

 private:
  enum class Placement { Apart, OnTop, Other };

  /// Where the hull is in the box's frame: apart from the box along one of its axes (no
  /// contact, whatever else), standing within its top face (kEdgeInset; static box or not, the
  /// geometry is the same; deepest_ is then its lowest vertex's height over the face), or
  /// anywhere else.
  Placement place(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                  bool box_first) {
    const btCollisionObjectWrapper* hull_wrap = box_first ? body1 : body0;
    const btCollisionObjectWrapper* box_wrap = box_first ? body0 : body1;
    const btConvexPolyhedron* hull =
        static_cast<const btConvexHullShape*>(hull_wrap->getCollisionShape())
            ->getConvexPolyhedron();
    if (!hull)
      return Placement::Other;
    const btVector3 half =
        static_cast<const btBoxShape*>(box_wrap->getCollisionShape())->getHalfExtentsWithMargin();
    const btTransform hull_in_box =
        box_wrap->getWorldTransform().inverseTimes(hull_wrap->getWorldTransform());
    btVector3 lo(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT), hi = -lo;
    for (int i = 0; i < hull->m_vertices.size(); ++i) {
      const btVector3 p = hull_in_box(hull->m_vertices[i]);
      lo.setMin(p);
      hi.setMax(p);
    }
    for (int a = 0; a < 3; ++a)
      if (lo[a] > half[a] || hi[a] < -half[a])
        return Placement::Apart;
    deepest_ = lo.z() - half.z();
    const bool within = -lo.x() <= half.x() - kEdgeInset && hi.x() <= half.x() - kEdgeInset &&
                        -lo.y() <= half.y() - kEdgeInset && hi.y() <= half.y() - kEdgeInset;
    return within && deepest_ >= -kMaxDepth ? Placement::OnTop : Placement::Other;
  }

  /// The incident face's vertices as contacts with the plane z = top of the box's frame.
  void addFaceContacts(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                       bool box_first, btManifoldResult* result) const {
    const btCollisionObjectWrapper* hull_wrap = box_first ? body1 : body0;
    const btCollisionObjectWrapper* box_wrap = box_first ? body0 : body1;
    const btConvexPolyhedron& hull =
        *static_cast<const btConvexHullShape*>(hull_wrap->getCollisionShape())
             ->getConvexPolyhedron();
    const btScalar top = static_cast<const btBoxShape*>(box_wrap->getCollisionShape())
                             ->getHalfExtentsWithMargin()
                             .z();
    const btTransform& hull_pose = hull_wrap->getWorldTransform();
    const btTransform& box_pose = box_wrap->getWorldTransform();
    const btVector3 up = box_pose.getBasis().getColumn(2);
    const btScalar plane = -top - up.dot(box_pose.getOrigin());  // up . x + plane = 0
    int incident = 0;
    btScalar most = BT_LARGE_FLOAT;
    for (int f = 0; f < hull.m_faces.size(); ++f) {
      const btScalar* n = hull.m_faces[f].m_plane;
      const btScalar d = (hull_pose.getBasis() * btVector3(n[0], n[1], n[2])).dot(up);
      if (d < most) {
        most = d;
        incident = f;
      }
    }
    // The manifold's normal points from its second body to its first, its point lies on the
    // second: with the box first, the hull's vertex itself, pushed down; else the vertex on
    // the face, pushed up.
    const btVector3 normal = box_first ? -up : up;
    const btScalar threshold = manifold_->getContactBreakingThreshold();
    const btAlignedObjectArray<int>& face = hull.m_faces[incident].m_indices;
    for (int k = 0; k < face.size(); ++k) {
      const btVector3 vertex = hull_pose * hull.m_vertices[face[k]];
      const btScalar depth = up.dot(vertex) + plane;
      if (depth <= threshold)
        result->addContactPoint(normal, box_first ? vertex : vertex - up * depth, depth);
    }
  }

  btCollisionAlgorithmCreateFunc* fallback_create_;
  btCollisionAlgorithm* fallback_ = nullptr;
  btPersistentManifold* manifold_;
  bool own_manifold_ = false;
  btScalar deepest_ = 0;  // of the last place()
};

}  // namespace

// Bullet's pool hands out blocks of its largest algorithm's size without checking (Bullet 3.24,
// btPoolAllocator::allocate): this one must be no larger than the convex one.
static_assert(sizeof(SupportContactAlgorithm) <= sizeof(btConvexConvexAlgorithm));

btCollisionAlgorithm* SupportContacts::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(SupportContactAlgorithm));
  return new (memory) SupportContactAlgorithm(ci, body0, body1, fallback);
}

SupportContacts::SupportContacts(btCollisionDispatcher& dispatcher,
                                 btCollisionConfiguration& configuration) {
  hull_box_.fallback = configuration.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE,
                                                                     BOX_SHAPE_PROXYTYPE);
  box_hull_.fallback = configuration.getCollisionAlgorithmCreateFunc(BOX_SHAPE_PROXYTYPE,
                                                                     CONVEX_HULL_SHAPE_PROXYTYPE);
  dispatcher.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
                                         &hull_box_);
  dispatcher.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE,
                                         &box_hull_);
}

}  // namespace nidplan::sim
