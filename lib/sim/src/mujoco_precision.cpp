// restore_precision(): undo mj_saveLastXML's 6-digit rounding (see the header).
#include <algorithm>

#include "rpc/sim/mujoco_model.hpp"

namespace rpc::sim {

namespace {

void copy_n(const mjtNum* from, mjtNum* to, int n) { std::copy(from, from + n, to); }

void restore_geoms(const mjModel* src, int b_src, mjModel* dst, int b_dst) {
  const int n = std::min(src->body_geomnum[b_src], dst->body_geomnum[b_dst]);
  for (int k = 0; k < n; ++k) {
    const int gs = src->body_geomadr[b_src] + k;
    const int gd = dst->body_geomadr[b_dst] + k;
    if (src->geom_type[gs] != dst->geom_type[gd]) continue;
    copy_n(src->geom_pos + 3 * gs, dst->geom_pos + 3 * gd, 3);
    copy_n(src->geom_quat + 4 * gs, dst->geom_quat + 4 * gd, 4);
    copy_n(src->geom_size + 3 * gs, dst->geom_size + 3 * gd, 3);
    dst->geom_rbound[gd] = src->geom_rbound[gs];
  }
}

}  // namespace

void restore_precision(const mjModel* src, mjModel* dst) {
  for (int bd = 0; bd < dst->nbody; ++bd) {
    const char* name = mj_id2name(dst, mjOBJ_BODY, bd);
    const int bs = bd == 0 ? 0 : (name ? mj_name2id(src, mjOBJ_BODY, name) : -1);
    if (bs < 0) continue;
    copy_n(src->body_pos + 3 * bs, dst->body_pos + 3 * bd, 3);
    copy_n(src->body_quat + 4 * bs, dst->body_quat + 4 * bd, 4);
    copy_n(src->body_ipos + 3 * bs, dst->body_ipos + 3 * bd, 3);
    copy_n(src->body_iquat + 4 * bs, dst->body_iquat + 4 * bd, 4);
    copy_n(src->body_inertia + 3 * bs, dst->body_inertia + 3 * bd, 3);
    dst->body_mass[bd] = src->body_mass[bs];
    dst->body_subtreemass[bd] = src->body_subtreemass[bs];
    restore_geoms(src, bs, dst, bd);
  }
  for (int jd = 0; jd < dst->njnt; ++jd) {
    const char* name = mj_id2name(dst, mjOBJ_JOINT, jd);
    const int js = name ? mj_name2id(src, mjOBJ_JOINT, name) : -1;
    if (js < 0) continue;
    copy_n(src->jnt_pos + 3 * js, dst->jnt_pos + 3 * jd, 3);
    copy_n(src->jnt_axis + 3 * js, dst->jnt_axis + 3 * jd, 3);
    copy_n(src->jnt_range + 2 * js, dst->jnt_range + 2 * jd, 2);
    const int nq = src->jnt_type[js] == mjJNT_FREE ? 7 : (src->jnt_type[js] == mjJNT_BALL ? 4 : 1);
    copy_n(src->qpos0 + src->jnt_qposadr[js], dst->qpos0 + dst->jnt_qposadr[jd], nq);
    copy_n(src->qpos_spring + src->jnt_qposadr[js], dst->qpos_spring + dst->jnt_qposadr[jd], nq);
  }
  mjData* d = mj_makeData(dst);
  mj_setConst(dst, d);
  mj_deleteData(d);
}

}  // namespace rpc::sim
