id: syn-1558
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l+walk_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
  left_arm_pose: walk_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: LEG_B, length: 0.2639617172149511, volume: 0.26149696561024954, height: 0.2280237937871778}
- {id: 1, label: ARM_B, length: 0.18690476222737126, volume: 0.09804450438300742,
  height: 0.8291783707865168}
- {id: 2, label: BODY, length: 0.08516607994652627, volume: 0.19352663519892113, height: 0.5958360872438863}
- {id: 3, label: LEG_A, length: 0.21789895125946926, volume: 0.24086311530681054,
  height: 0.4107974787613045}
- {id: 4, label: HEAD, length: 0.0861643643269085, volume: 0.11193526635198922, height: 0.786186384666226}
- {id: 5, label: ARM_A, length: 0.15990412502477377, volume: 0.09413351314902227,
  height: 0.6141653290529696}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
