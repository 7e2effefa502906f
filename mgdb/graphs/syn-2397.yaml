id: syn-2397
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2702955935646183, volume: 0.2389196675900277, height: 0.4682692307692307}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.12750187161920923, volume: 0.2203755001538935,
  height: 0.8846153846153845}
- {id: 2, label: BODY_ARM, length: 0.10803637024947516, volume: 0.1772853185595568,
  height: 0.6730769230769231}
- {id: 3, label: LEG_A, length: 0.3195302798402054, volume: 0.2600030778701139, height: 0.2764423076923077}
- {id: 4, label: ARM_A, length: 0.174635884726492, volume: 0.10341643582640812, height: 0.6817168338907469}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
