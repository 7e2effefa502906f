id: syn-4339
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.17081257940410322, volume: 0.07968073593073594,
  height: 0.8417508417508418}
- {id: 1, label: BODY, length: 0.01775191169061765, volume: 0.027191558441558444,
  height: 0.7345679012345678}
- {id: 2, label: HEAD, length: 0.08142375123111385, volume: 0.12067099567099566, height: 0.8456790123456789}
- {id: 3, label: LEG_B, length: 0.24082225268156573, volume: 0.2621753246753247, height: 0.24993701184177372}
- {id: 4, label: LOWBODY, length: 0.06377773452063942, volume: 0.17708333333333334,
  height: 0.6296296296296297}
- {id: 5, label: ARM_A, length: 0.16750765315427532, volume: 0.09158549783549784,
  height: 0.8175582990397804}
- {id: 6, label: LEG_A, length: 0.23327465549930496, volume: 0.24080086580086582,
  height: 0.272153635116598}
- {id: 7, label: UNLABELED, length: 0.024629461818379897, volume: 0.0008116883116883117,
  height: 0.9670781893004115}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
