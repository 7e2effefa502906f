id: syn-3286
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03164008595036436, volume: 0.002602970448629613,
  height: 0.9173838209982789}
- {id: 1, label: ARM_B, length: 0.1521765561082061, volume: 0.09049150206706477, height: 0.8748542557326078}
- {id: 2, label: UNLABELED, length: 0.018805838209274443, volume: 0.001148369315571888,
  height: 0.9156626506024097}
- {id: 3, label: BODY, length: 0.0665429560732348, volume: 0.161384167815036, height: 0.6867469879518072}
- {id: 4, label: LEG_A, length: 0.24343290767635947, volume: 0.26397182667279134,
  height: 0.2739848282016956}
- {id: 5, label: UNLABELED, length: 0.01192232538150694, volume: 0.00382789771857296,
  height: 0.7951807228915664}
- {id: 6, label: LEG_A, length: 0.021070647406203766, volume: 0.02135966926963712,
  height: 0.5807228915662651}
- {id: 7, label: HEAD, length: 0.07318657619757461, volume: 0.11782269177767571, height: 0.9036144578313253}
- {id: 8, label: ARM_A, length: 0.18880951470156732, volume: 0.15548920532843363,
  height: 0.7459552495697074}
- {id: 9, label: LEG_B, length: 0.19241259229570823, volume: 0.18190169958658708,
  height: 0.457257601835915}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 7]
- [5, 8]
- [6, 8]
- [6, 9]
- [7, 8]
- [8, 9]
