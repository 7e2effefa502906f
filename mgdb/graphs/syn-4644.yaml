id: syn-4644
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1545
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1545
nodes:
- {id: 0, label: ARM_B, length: 0.2101046251751886, volume: 0.10703130422711181, height: 0.7763951734539971}
- {id: 1, label: LEG_B, length: 0.17224122433098807, volume: 0.143680155479975, height: 0.20730550284629978}
- {id: 2, label: BODY_LEGS, length: 0.14206193775524137, volume: 0.39092108003054066,
  height: 0.41745730550284643}
- {id: 3, label: UNLABELED, length: 0.01153801735278445, volume: 0.0022211425001735265,
  height: 0.6323529411764706}
- {id: 4, label: HEAD, length: 0.08883833308059463, volume: 0.11223710696189351, height: 0.7720588235294119}
- {id: 5, label: UNLABELED, length: 0.013927618987994198, volume: 0.009023391406954951,
  height: 0.6544117647058824}
- {id: 6, label: LEG_A, length: 0.1939424117378223, volume: 0.14694245852710489, height: 0.16479238754325262}
- {id: 7, label: ARM_A, length: 0.12216969880006828, volume: 0.060248490317206915,
  height: 0.7072192513368986}
- {id: 8, label: BODY, length: 0.04517613277931805, volume: 0.027694870549038658,
  height: 0.6158088235294118}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 7]
- [5, 8]
- [7, 8]
