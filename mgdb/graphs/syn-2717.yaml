id: syn-2717
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.11101896648337917, volume: 0.08229528282622013,
  height: 0.7280487804878047}
- {id: 1, label: BODY, length: 0.0353408294480052, volume: 0.021033285685113333, height: 0.7881097560975611}
- {id: 2, label: LOWBODY, length: 0.06936145072786563, volume: 0.08709413926894016,
  height: 0.689459930313589}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.09518936313454683, volume: 0.18623647130896465,
  height: 0.8956639566395664}
- {id: 4, label: LOWBODY, length: 0.04718748728936778, volume: 0.04737594445578925,
  height: 0.6201219512195122}
- {id: 5, label: LEG_B, length: 0.2976432473739819, volume: 0.28813559322033894, height: 0.28778310104529614}
- {id: 6, label: ARM_A, length: 0.11344606491357344, volume: 0.0892383091688789, height: 0.7276422764227641}
- {id: 7, label: LEG_A, length: 0.23081259062928008, volume: 0.19859097406575452,
  height: 0.4527439024390242}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
