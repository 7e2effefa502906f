id: syn-2857
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17197698930108155, volume: 0.08901884340480833,
  height: 0.7898134863701577}
- {id: 1, label: LEG_B, length: 0.25291850350679745, volume: 0.2613168724279835, height: 0.2706703482129161}
- {id: 2, label: LOWBODY, length: 0.06993299884688832, volume: 0.1773879142300195,
  height: 0.6885162601626017}
- {id: 3, label: BODY, length: 0.016456399203198403, volume: 0.021550790556638513,
  height: 0.7987804878048781}
- {id: 4, label: HEAD, length: 0.06942874872878153, volume: 0.10623781676413255, height: 0.9085365853658537}
- {id: 5, label: ARM_A, length: 0.1991286627322353, volume: 0.09822395494910116, height: 0.8828078524687686}
- {id: 6, label: LEG_A, length: 0.22015769768101745, volume: 0.24626380766731645,
  height: 0.45857118145649534}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
