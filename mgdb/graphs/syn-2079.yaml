id: syn-2079
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.17286981633494328, volume: 0.11837862736066328,
  height: 0.7081529581529582}
- {id: 1, label: LEG_B, length: 0.25509510090026194, volume: 0.24781206817134963,
  height: 0.2677970177970177}
- {id: 2, label: BODY, length: 0.07420102756988163, volume: 0.18876093965914326, height: 0.6666666666666667}
- {id: 3, label: HEAD_UPARM, length: 0.2534523219111551, volume: 0.22238599723629662,
  height: 0.9484378670425183}
- {id: 4, label: LEG_A, length: 0.244381733283758, volume: 0.2226623675725472, height: 0.28583453583453583}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
