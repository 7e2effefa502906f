id: syn-3796
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1410
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1410
nodes:
- {id: 0, label: ARM_A, length: 0.12106060307103642, volume: 0.09905362776025237,
  height: 0.6690058479532164}
- {id: 1, label: LEG_A, length: 0.26121137121804366, volume: 0.23785488958990536,
  height: 0.26584317937701396}
- {id: 2, label: LOWBODY, length: 0.06682803903576091, volume: 0.09110410094637224,
  height: 0.6461722488038276}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.12375412881307687, volume: 0.23608832807570976,
  height: 0.8679197994987468}
- {id: 4, label: LEG_B, length: 0.2629494938370441, volume: 0.2343217665615142, height: 0.2724780701754387}
- {id: 5, label: BODY, length: 0.056787839946859583, volume: 0.02170347003154574,
  height: 0.683157894736842}
- {id: 6, label: ARM_B, length: 0.10740852407817854, volume: 0.07987381703470031,
  height: 0.6375}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [5, 6]
