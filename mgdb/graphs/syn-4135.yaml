id: syn-4135
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 270
nodes:
- {id: 0, label: LEG_A, length: 0.21907518929994413, volume: 0.1767314464588496, height: 0.2395713738997321}
- {id: 1, label: ARM_A, length: 0.19722077432833104, volume: 0.10799530455197599,
  height: 0.868421052631579}
- {id: 2, label: LOWBODY, length: 0.11482067736958847, volume: 0.31733402895526275,
  height: 0.664179104477612}
- {id: 3, label: LEG_B, length: 0.21664446529635115, volume: 0.19316551454284595,
  height: 0.2682302771855011}
- {id: 4, label: BODY, length: 0.01975254290711938, volume: 0.017216642754662836,
  height: 0.8432835820895521}
- {id: 5, label: HEAD, length: 0.07067337817422989, volume: 0.10277814008086604, height: 0.9415422885572139}
- {id: 6, label: ARM_B, length: 0.16181297262443586, volume: 0.0847789226555367, height: 0.8387096774193548}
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
