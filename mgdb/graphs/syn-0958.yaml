id: syn-0958
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16344499627478376, volume: 0.10526778647436462,
  height: 0.8428030303030303}
- {id: 1, label: BODY, length: 0.06137052938604942, volume: 0.15407615864919533, height: 0.6526806526806527}
- {id: 2, label: HEAD, length: 0.1342864544347579, volume: 0.14334711107202536, height: 0.9215367965367964}
- {id: 3, label: LEG_B, length: 0.2467358510607147, volume: 0.2615425204467505, height: 0.27813852813852813}
- {id: 4, label: ARM_A, length: 0.16652838327885655, volume: 0.10658693166827897,
  height: 0.843276515151515}
- {id: 5, label: LEG_A, length: 0.2276337855648377, volume: 0.22917949168938528, height: 0.28713968957871394}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
