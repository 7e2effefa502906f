id: syn-4112
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 900
nodes:
- {id: 0, label: LEG_B, length: 0.2268453428760911, volume: 0.24532253560457978, height: 0.24247538677918423}
- {id: 1, label: ARM_B, length: 0.18340491853949192, volume: 0.10611561016475847,
  height: 0.7654272151898734}
- {id: 2, label: LOWBODY, length: 0.08390385415411791, volume: 0.20469142697570517,
  height: 0.6012658227848101}
- {id: 3, label: LEG_A, length: 0.22844351879457223, volume: 0.2361072326165876, height: 0.2852969814995131}
- {id: 4, label: BODY, length: 0.01847562342188012, volume: 0.02359676068137392, height: 0.7151898734177216}
- {id: 5, label: HEAD, length: 0.08230250380916827, volume: 0.11519128734990228, height: 0.8354430379746836}
- {id: 6, label: ARM_A, length: 0.17662423840467836, volume: 0.068975146607093, height: 0.850210970464135}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
