id: syn-4319
topology: ARM+BODY_UPARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 600
nodes:
- {id: 0, label: LOWARM_A, length: 0.1394440398924369, volume: 0.10301507537688441,
  height: 0.5630630630630629}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.10883443007826452, volume: 0.18919597989949746,
  height: 0.8851351351351352}
- {id: 2, label: LEG_B, length: 0.23404334245497938, volume: 0.19685929648241204,
  height: 0.24607165304839715}
- {id: 3, label: UNLABELED, length: 0.013189924364938307, volume: 0.0092964824120603,
  height: 0.5405405405405405}
- {id: 4, label: BODY_UPARM, length: 0.10223946789579534, volume: 0.19271356783919597,
  height: 0.6621621621621622}
- {id: 5, label: ARM_A, length: 0.13086226288829386, volume: 0.10653266331658291,
  height: 0.6716001716001715}
- {id: 6, label: LEG_A, length: 0.24586570574018413, volume: 0.20138190954773869,
  height: 0.25160875160875157}
- {id: 7, label: UNLABELED, length: 0.02552082668510769, volume: 0.0010050251256281406,
  height: 0.5281531531531533}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [5, 7]
