id: syn-4135
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.1688383903185718, volume: 0.08935466078323222, height: 0.7800925925925926}
- {id: 1, label: UNLABELED, length: 0.0146924857753324, volume: 0.008687258687258687,
  height: 0.8040123456790124}
- {id: 2, label: HEAD, length: 0.0748158111736242, volume: 0.1150027578599007, height: 0.914814814814815}
- {id: 3, label: BODY, length: 0.09052023386177123, volume: 0.21911196911196912, height: 0.6672113289760349}
- {id: 4, label: LEG_B, length: 0.2214101068787763, volume: 0.24489795918367346, height: 0.29728835978835977}
- {id: 5, label: ARM_A, length: 0.17303095859611453, volume: 0.09721456150027578,
  height: 0.8887345679012344}
- {id: 6, label: LEG_A, length: 0.25669201339580955, volume: 0.22573083287369, height: 0.2724116161616162}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
