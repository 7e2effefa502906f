id: syn-3811
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1860
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1860
nodes:
- {id: 0, label: ARM_A, length: 0.096995239874317, volume: 0.08426053256657083, height: 0.6460526315789473}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.10911044554783104, volume: 0.22940367545943244,
  height: 0.8681077694235587}
- {id: 2, label: LEG_A, length: 0.2827423332879325, volume: 0.23840480060007502, height: 0.25932017543859653}
- {id: 3, label: BODY, length: 0.06343089664430772, volume: 0.10288786098262284, height: 0.6452429149797572}
- {id: 4, label: ARM_B, length: 0.1394682336476413, volume: 0.12014001750218778, height: 0.6365131578947367}
- {id: 5, label: LEG_B, length: 0.06079821975887109, volume: 0.09238654831853982,
  height: 0.5065789473684211}
- {id: 6, label: LEG_A, length: 0.1991238691705977, volume: 0.11326415801975247, height: 0.20740997229916902}
- {id: 7, label: LEG_B, length: 0.04833076206850169, volume: 0.019252406550818855,
  height: 0.4588815789473684}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
