id: syn-3607
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_l+knee_raised_r+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_l
  left_arm_pose: knee_raised_r
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16160237710474962, volume: 0.11081506600460217,
  height: 0.737037037037037}
- {id: 1, label: LEG_B, length: 0.21708149098890422, volume: 0.2379798958459489, height: 0.2725194330132602}
- {id: 2, label: BODY, length: 0.07246304761504707, volume: 0.1745185902870292, height: 0.6484053497942387}
- {id: 3, label: HEAD, length: 0.09891077363837822, volume: 0.13533971175971904, height: 0.8820987654320988}
- {id: 4, label: LEG_A, length: 0.23921607332684222, volume: 0.24155262201768196,
  height: 0.2503832808843701}
- {id: 5, label: ARM_A, length: 0.1633706049929627, volume: 0.09918856727625047, height: 0.8082437275985663}
- {id: 6, label: UNLABELED, length: 0.034164601035328916, volume: 0.0004238827661378225,
  height: 0.7901234567901235}
- {id: 7, label: UNLABELED, length: 0.013191031297786806, volume: 0.00018166404263049535,
  height: 0.7777777777777777}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
