id: syn-1695
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18424632136382102, volume: 0.09860319794155485,
  height: 0.8162768031189082}
- {id: 1, label: LEG_B, length: 0.21336820705834478, volume: 0.2688843962506892, height: 0.266374269005848}
- {id: 2, label: BODY, length: 0.05351614525298624, volume: 0.06285609263003124, height: 0.6403508771929826}
- {id: 3, label: UNLABELED, length: 0.012842289243089266, volume: 0.007627274398088585,
  height: 0.6900584795321638}
- {id: 4, label: LOWBODY, length: 0.042509064408968865, volume: 0.09014886969307111,
  height: 0.5951916829109812}
- {id: 5, label: HEAD, length: 0.10606937442763494, volume: 0.1184524903510384, height: 0.9038901601830664}
- {id: 6, label: ARM_A, length: 0.18260252079677744, volume: 0.09713287998529682,
  height: 0.8157894736842104}
- {id: 7, label: LEG_A, length: 0.20484607744837752, volume: 0.25629479875022976,
  height: 0.26105862947968217}
edges:
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 4]
- [1, 7]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [5, 6]
