id: syn-3628
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.16297305426930672, volume: 0.10672711677490503,
  height: 0.7675781249999999}
- {id: 1, label: LEG_B, length: 0.23523704169504375, volume: 0.25646366866805537,
  height: 0.278066037735849}
- {id: 2, label: BODY, length: 0.06029521965236578, volume: 0.14624433280235263, height: 0.6759615384615383}
- {id: 3, label: HEAD, length: 0.08655567091521907, volume: 0.1434260507290773, height: 0.8868421052631579}
- {id: 4, label: LEG_A, length: 0.2348765772621474, volume: 0.24561940938610463, height: 0.278066037735849}
- {id: 5, label: ARM_A, length: 0.16843633685826867, volume: 0.09870113956622963,
  height: 0.8536764705882353}
- {id: 6, label: UNLABELED, length: 0.02334857775192406, volume: 0.0009190050238941306,
  height: 0.8604166666666666}
- {id: 7, label: UNLABELED, length: 0.028277521595724532, volume: 0.0018992770493812033,
  height: 0.8446428571428571}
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
