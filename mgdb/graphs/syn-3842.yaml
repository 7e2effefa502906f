id: syn-3842
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_A, length: 0.1181320352712739, volume: 0.08325768382829724, height: 0.6298904538341158}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.13293132968020985, volume: 0.2729866424588251,
  height: 0.8732394366197184}
- {id: 2, label: LOWBODY, length: 0.042181874585216474, volume: 0.0754765918817274,
  height: 0.6267605633802816}
- {id: 3, label: BODY, length: 0.032326846648987946, volume: 0.026715082349889768,
  height: 0.7112676056338029}
- {id: 4, label: ARM_B, length: 0.1260503836519372, volume: 0.07819997406302684, height: 0.6775389177168272}
- {id: 5, label: LEG_A, length: 0.28578503430053037, volume: 0.23926857735702242,
  height: 0.27560819462227903}
- {id: 6, label: LEG_B, length: 0.26259249586184447, volume: 0.22409544806121126,
  height: 0.28906773977196504}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
