id: syn-3077
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.017887570067466416, volume: 0.0012364760432766616,
  height: 0.47938144329896903}
- {id: 1, label: UNLABELED, length: 0.03252579906594428, volume: 0.002936630602782071,
  height: 0.4639175257731959}
- {id: 2, label: ARM_B, length: 0.15888903468664653, volume: 0.10185471406491499,
  height: 0.6242101762554043}
- {id: 3, label: BODY, length: 0.07662282705706698, volume: 0.16839258114374034, height: 0.5876288659793814}
- {id: 4, label: UNLABELED, length: 0.01109394434651651, volume: 0.005023183925811438,
  height: 0.6804123711340206}
- {id: 5, label: HEAD, length: 0.07719652003498312, volume: 0.11754250386398764, height: 0.7680412371134021}
- {id: 6, label: ARM_A, length: 0.16145208019043497, volume: 0.10069551777434312,
  height: 0.8405283505154639}
- {id: 7, label: LEG_B, length: 0.2507266429127125, volume: 0.26491499227202475, height: 0.23444062619320344}
- {id: 8, label: LEG_A, length: 0.2136055816382288, volume: 0.23740340030911902, height: 0.40026893769610034}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]
