id: syn-3816
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2040
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2040
nodes:
- {id: 0, label: HEAD_BODY_UPARMS, length: 0.114519612287848, volume: 0.20791441093065222,
  height: 0.875}
- {id: 1, label: BODY, length: 0.046560136883736364, volume: 0.08610466615106985,
  height: 0.7033991228070174}
- {id: 2, label: ARM_B, length: 0.10324256530217424, volume: 0.09332302139726734,
  height: 0.6066337719298245}
- {id: 3, label: LOWBODY, length: 0.03941198018114639, volume: 0.06264501160092807,
  height: 0.606516290726817}
- {id: 4, label: ARM_A, length: 0.1594962734866963, volume: 0.08558906934777004, height: 0.6636155606407322}
- {id: 5, label: LEG_B, length: 0.25383915336357293, volume: 0.21629285898427428,
  height: 0.2714530892448511}
- {id: 6, label: LEG_A, length: 0.2829302784948258, volume: 0.24813096158803813, height: 0.2663802363050483}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 5]
- [3, 6]
- [5, 6]
