id: syn-0956
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.13934871636668958, volume: 0.10187578157565652,
  height: 0.8021978021978022}
- {id: 1, label: LEG_B, length: 0.22035483720068708, volume: 0.2631929970821175, height: 0.25587406015037595}
- {id: 2, label: BODY, length: 0.08529545061928395, volume: 0.07144643601500625, height: 0.6066176470588235}
- {id: 3, label: LOWBODY, length: 0.045121730791234216, volume: 0.07102959566486035,
  height: 0.5991071428571428}
- {id: 4, label: HEAD, length: 0.15099690292846515, volume: 0.1401417257190496, height: 0.9047619047619049}
- {id: 5, label: LEG_A, length: 0.2195336457269505, volume: 0.25060441850771153, height: 0.25587406015037595}
- {id: 6, label: ARM_A, length: 0.13934871636668958, volume: 0.10170904543559817,
  height: 0.8021978021978022}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
