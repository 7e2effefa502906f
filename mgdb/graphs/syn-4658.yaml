id: syn-4658
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_A, length: 0.17287299833062789, volume: 0.08744751701172723,
  height: 0.8717310087173101}
- {id: 1, label: UNLABELED, length: 0.02515676585666472, volume: 0.001013464601129289,
  height: 0.6876712328767124}
- {id: 2, label: HEAD, length: 0.05596738582041382, volume: 0.11350803532648036, height: 0.947945205479452}
- {id: 3, label: BODY, length: 0.026227994193334426, volume: 0.03590560301143767,
  height: 0.8561643835616438}
- {id: 4, label: ARM_B, length: 0.1916899825575006, volume: 0.11676560011582451, height: 0.7193737769080236}
- {id: 5, label: LOWBODY, length: 0.09341841412270047, volume: 0.22665411900970028,
  height: 0.7054794520547947}
- {id: 6, label: LEG_B, length: 0.22385886562563934, volume: 0.21333429853771535,
  height: 0.2945205479452055}
- {id: 7, label: LEG_A, length: 0.21080759349311873, volume: 0.20537136238598522,
  height: 0.33561643835616434}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
