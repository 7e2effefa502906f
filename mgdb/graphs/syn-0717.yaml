id: syn-0717
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_r+knee_raised_r+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_r
  left_arm_pose: knee_raised_r
  right_arm_pose: rest
nodes:
- {id: 0, label: LEG_B, length: 0.2512037567885515, volume: 0.23575594436967245, height: 0.2605218855218855}
- {id: 1, label: ARM_B, length: 0.159889108738973, volume: 0.10901749663526245, height: 0.7653356481481481}
- {id: 2, label: HEAD, length: 0.08387914563607911, volume: 0.12516823687752354, height: 0.8953993055555556}
- {id: 3, label: BODY, length: 0.0846134242246712, volume: 0.20513683266038582, height: 0.6734664351851851}
- {id: 4, label: LEG_A, length: 0.24740517665324008, volume: 0.23205473306415433,
  height: 0.27789069557362245}
- {id: 5, label: ARM_A, length: 0.1730093879584851, volume: 0.09286675639300135, height: 0.8222656249999999}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
