id: syn-4435
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2670
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2670
nodes:
- {id: 0, label: LOWARM_A, length: 0.05661210928525386, volume: 0.010680228862047041,
  height: 0.7307692307692308}
- {id: 1, label: ARM_A, length: 0.0861771039788276, volume: 0.10311506675143037, height: 0.7829059829059829}
- {id: 2, label: LOWBODY, length: 0.05209938576099297, volume: 0.03356643356643356,
  height: 0.717948717948718}
- {id: 3, label: BODY, length: 0.028198837978575066, volume: 0.03394787031150667,
  height: 0.8213675213675214}
- {id: 4, label: HEAD, length: 0.06172736418571852, volume: 0.1034965034965035, height: 0.9222999222999221}
- {id: 5, label: LEG_A, length: 0.22222970369123468, volume: 0.16439923712650983,
  height: 0.22274338127996662}
- {id: 6, label: ARM_B, length: 0.1656206656287008, volume: 0.08264462809917354, height: 0.9256961676316515}
- {id: 7, label: BODY_LEGS, length: 0.10703986825224453, volume: 0.2920534011443102,
  height: 0.6149776149776149}
- {id: 8, label: LOWBODY, length: 0.02212013768815436, volume: 0.028353464717101075,
  height: 0.7692307692307692}
- {id: 9, label: LEG_B, length: 0.19817482355029778, volume: 0.1477431659249841, height: 0.23120753889984655}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 8]
- [2, 7]
- [2, 8]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 6]
- [5, 7]
- [5, 9]
- [7, 8]
- [7, 9]
