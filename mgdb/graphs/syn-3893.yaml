id: syn-3893
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1650
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1650
nodes:
- {id: 0, label: LEG_B, length: 0.22504840843186977, volume: 0.22931841831425595,
  height: 0.32397332397332385}
- {id: 1, label: ARM_B, length: 0.16220053272215665, volume: 0.11186264308012486,
  height: 0.66504329004329}
- {id: 2, label: LOWBODY, length: 0.09673037114942681, volume: 0.1839229968782518,
  height: 0.6433982683982683}
- {id: 3, label: LEG_A, length: 0.25863279376732773, volume: 0.22918834547346512,
  height: 0.27272727272727265}
- {id: 4, label: HEAD, length: 0.09236521967375036, volume: 0.13579604578563995, height: 0.8896103896103894}
- {id: 5, label: BODY, length: 0.018418948596587624, volume: 0.0136576482830385, height: 0.7647907647907648}
- {id: 6, label: ARM_A, length: 0.14660372565888127, volume: 0.09625390218522371,
  height: 0.6457745153397327}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]
