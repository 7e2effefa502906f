id: syn-3760
topology: ARM*2+BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_B, length: 0.1182986971590664, volume: 0.10305688120727462, height: 0.6778947368421054}
- {id: 1, label: LEG_B, length: 0.27790786779389504, volume: 0.24571133754675611,
  height: 0.2684633569739952}
- {id: 2, label: LOWBODY, length: 0.07178754797158365, volume: 0.12885334709144847,
  height: 0.6603703703703704}
- {id: 3, label: BODY, length: 0.11885361310571083, volume: 0.1859925190248936, height: 0.8792982456140349}
- {id: 4, label: ARM_A, length: 0.135458362872225, volume: 0.09093254224171289, height: 0.6921212121212122}
- {id: 5, label: LEG_A, length: 0.27769391109751906, volume: 0.24545337288791438,
  height: 0.2575056689342404}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
