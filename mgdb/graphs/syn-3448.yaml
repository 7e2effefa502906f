id: syn-3448
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.019829597533408624, volume: 0.0013825438807405625,
  height: 0.7111111111111111}
- {id: 1, label: UNLABELED, length: 0.014786274619532622, volume: 0.0008415484491464293,
  height: 0.7191358024691358}
- {id: 2, label: ARM_B, length: 0.1754886282515412, volume: 0.11006251502765087, height: 0.7921254587921255}
- {id: 3, label: LEG_B, length: 0.2026276615720575, volume: 0.2391800913681173, height: 0.27858293075684387}
- {id: 4, label: BODY, length: 0.06557792168231302, volume: 0.1710146669872565, height: 0.6489197530864198}
- {id: 5, label: HEAD, length: 0.09068084248855629, volume: 0.1271339264246213, height: 0.8820987654320988}
- {id: 6, label: LEG_A, length: 0.218293957406682, volume: 0.2392402019716278, height: 0.2505446623093681}
- {id: 7, label: ARM_A, length: 0.17548862825154124, volume: 0.10904063476797306,
  height: 0.7921254587921254}
- {id: 8, label: UNLABELED, length: 0.017396890660958734, volume: 0.0007213272421255108,
  height: 0.7191358024691358}
- {id: 9, label: UNLABELED, length: 0.019829597533408645, volume: 0.0013825438807405625,
  height: 0.7111111111111111}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
