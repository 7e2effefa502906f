id: syn-2263
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.204533755657515, volume: 0.11142638036809817, height: 0.740495137046861}
- {id: 1, label: LEG_B, length: 0.29909172692541236, volume: 0.25015337423312883,
  height: 0.40394790394790386}
- {id: 2, label: BODY_ARM, length: 0.09384140609868175, volume: 0.20805214723926382,
  height: 0.6725427350427351}
- {id: 3, label: HEAD_UPARM, length: 0.11310896280027208, volume: 0.1896472392638037,
  height: 0.8846153846153845}
- {id: 4, label: LEG_A, length: 0.2894241485181188, volume: 0.24072085889570555, height: 0.2701400254591743}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
