id: syn-0158
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17864658007687853, volume: 0.09976500747703483,
  height: 0.6352040816326531}
- {id: 1, label: LEG_B, length: 0.24612223637985864, volume: 0.26052125614185, height: 0.23185941043083896}
- {id: 2, label: BODY, length: 0.0724272395741257, volume: 0.18340098269600513, height: 0.582232893157263}
- {id: 3, label: HEAD, length: 0.08015805493262852, volume: 0.11226233710745567, height: 0.7698412698412699}
- {id: 4, label: LEG_A, length: 0.24612223637985864, volume: 0.2491988891262551, height: 0.23185941043083896}
- {id: 5, label: ARM_A, length: 0.17652365265664993, volume: 0.09485152745139928,
  height: 0.8285714285714284}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
