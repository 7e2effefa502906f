id: syn-3583
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r+walk_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
  left_arm_pose: walk_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.10748529753859407, volume: 0.09660001186732331,
  height: 0.8309597523219814}
- {id: 1, label: UNLABELED, length: 0.030418492560802892, volume: 0.003144840681184358,
  height: 0.9235294117647059}
- {id: 2, label: HEAD_UPARM, length: 0.17870981438118744, volume: 0.1476888387824126,
  height: 0.919934640522876}
- {id: 3, label: LEG_B, length: 0.2256177082261913, volume: 0.23817717913724556, height: 0.3885088919288645}
- {id: 4, label: BODY, length: 0.07135550657299869, volume: 0.16774461520204115, height: 0.6477508650519032}
- {id: 5, label: LEG_A, length: 0.23871608071628878, volume: 0.24031329733578585,
  height: 0.2602076124567474}
- {id: 6, label: ARM_A, length: 0.1476971000039368, volume: 0.10633121699400697, height: 0.688655462184874}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
