id: syn-0170
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18906351242143288, volume: 0.1039179675543312, height: 0.5205882352941176}
- {id: 1, label: LOWBODY, length: 0.08162429467659463, volume: 0.17355371900826447,
  height: 0.4919467787114846}
- {id: 2, label: BODY, length: 0.01479251900096214, volume: 0.010407101316192225,
  height: 0.6029411764705882}
- {id: 3, label: HEAD, length: 0.08588540905723435, volume: 0.1078971533516988, height: 0.7205882352941178}
- {id: 4, label: LEG_B, length: 0.23374783715898503, volume: 0.2571166207529844, height: 0.19965553789083196}
- {id: 5, label: ARM_A, length: 0.16268574002903405, volume: 0.08968472604836243,
  height: 0.8088235294117647}
- {id: 6, label: LEG_A, length: 0.23220068765575702, volume: 0.2574227119681665, height: 0.20523735810113514}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
