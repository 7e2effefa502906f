id: syn-2574
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.023180951783088287, volume: 0.0005328218243819267,
  height: 0.6547368421052632}
- {id: 1, label: ARM_B, length: 0.1743592173848126, volume: 0.10613810741687979, height: 0.7153884711779448}
- {id: 2, label: LOWBODY, length: 0.08486553428108325, volume: 0.20332480818414322,
  height: 0.6109391124871002}
- {id: 3, label: LEG_B, length: 0.2378127909716823, volume: 0.24637681159420288, height: 0.2852425180598555}
- {id: 4, label: BODY, length: 0.014000502619907663, volume: 0.01896845694799659,
  height: 0.7157894736842106}
- {id: 5, label: LEG_A, length: 0.21858021515432885, volume: 0.22208013640238705,
  height: 0.2631578947368421}
- {id: 6, label: HEAD, length: 0.07116200406987844, volume: 0.09867860187553282, height: 0.8079532163742689}
- {id: 7, label: ARM_A, length: 0.0883586912410098, volume: 0.08194799658994033, height: 0.7971104231166151}
- {id: 8, label: UNLABELED, length: 0.020160601362098178, volume: 0.0009590792838874681,
  height: 0.9885964912280701}
- {id: 9, label: LOWARM_A, length: 0.06751949113211059, volume: 0.020993179880647913,
  height: 0.9241565452091768}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
- [4, 7]
- [6, 7]
- [6, 9]
- [7, 9]
- [8, 9]
