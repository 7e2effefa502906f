id: syn-4108
topology: ARM*2+ARM_C+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_C, length: 0.08443102349007583, volume: 0.029161762782790635,
  height: 0.634703196347032}
- {id: 1, label: ARM_B, length: 0.12739075310821585, volume: 0.08918530142539557,
  height: 0.7577505407354002}
- {id: 2, label: ARM_A, length: 0.10757782722780025, volume: 0.06355433503334641,
  height: 0.7835616438356164}
- {id: 3, label: LEG_B, length: 0.15535987044945326, volume: 0.06983130639466457,
  height: 0.11986301369863016}
- {id: 4, label: BODY, length: 0.024759993505172984, volume: 0.027723290179155223,
  height: 0.8013698630136986}
- {id: 5, label: BODY_LEGS, length: 0.24533831979667298, volume: 0.5510657774290572,
  height: 0.5273972602739726}
- {id: 6, label: LEG_A, length: 0.15796863605313105, volume: 0.07166208970838238,
  height: 0.14632627646326277}
- {id: 7, label: HEAD, length: 0.09717357636947778, volume: 0.09781613704720805, height: 0.9109589041095891}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
