id: syn-0178
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.20533694735007701, volume: 0.09885990941746058,
  height: 0.7002849002849003}
- {id: 1, label: LEG_B, length: 0.2948493906916814, volume: 0.23395283460877714, height: 0.24858299595141695}
- {id: 2, label: BODY_ARM, length: 0.10583690071377418, volume: 0.25066375136654695,
  height: 0.6307692307692306}
- {id: 3, label: HEAD_UPARM, length: 0.10404789381317647, volume: 0.17351241605497425,
  height: 0.8769230769230768}
- {id: 4, label: LEG_A, length: 0.2899288674312909, volume: 0.24301108855224116, height: 0.2575091575091575}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
