id: syn-3169
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose+walk_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
  left_arm_pose: walk_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.026472408889274657, volume: 0.0011982326069048155,
  height: 0.9618473895582331}
- {id: 1, label: ARM_B, length: 0.17279630967652665, volume: 0.09795551561446865,
  height: 0.8866052445074417}
- {id: 2, label: UNLABELED, length: 0.019173065331912313, volume: 0.0007488953793155097,
  height: 0.9734939759036144}
- {id: 3, label: LEG_B, length: 0.22939729394076852, volume: 0.24698569609825508,
  height: 0.2673334848829279}
- {id: 4, label: BODY, length: 0.0719886603263386, volume: 0.20115329888414588, height: 0.6693440428380188}
- {id: 5, label: HEAD, length: 0.08265983979007008, volume: 0.11914925484909758, height: 0.9023462270133165}
- {id: 6, label: LEG_A, length: 0.22939729394076852, volume: 0.24091964352579945,
  height: 0.26710616049102065}
- {id: 7, label: ARM_A, length: 0.16811512810434065, volume: 0.09188946304201304,
  height: 0.6914932457101132}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
