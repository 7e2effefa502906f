id: syn-4182
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 330
nodes:
- {id: 0, label: UNLABELED, length: 0.025411227276528777, volume: 0.0009317183548515904,
  height: 0.9946581196581198}
- {id: 1, label: LEG_B, length: 0.07745716372652495, volume: 0.044589378410754686,
  height: 0.9590455840455842}
- {id: 2, label: LEG_A, length: 0.1585814770709969, volume: 0.1899374417676028, height: 0.7434188034188033}
- {id: 3, label: ARM_B, length: 0.135863039752086, volume: 0.09689870890456541, height: 0.8455433455433458}
- {id: 4, label: ARM_A, length: 0.17393848076961999, volume: 0.09516837481698388,
  height: 0.7183372183372183}
- {id: 5, label: BODY, length: 0.08408872908658241, volume: 0.17449753760149073, height: 0.6554898093359631}
- {id: 6, label: HEAD, length: 0.08266550049197798, volume: 0.11247171569279914, height: 0.8452991452991453}
- {id: 7, label: LEG_A, length: 0.2619943818256829, volume: 0.2855051244509516, height: 0.2886473429951692}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
