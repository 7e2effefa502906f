id: syn-4667
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_A, length: 0.16136541568239085, volume: 0.08774495466510676,
  height: 0.7281012658227847}
- {id: 1, label: BODY, length: 0.08003885122782793, volume: 0.15070195963732086, height: 0.6579465541490858}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.12542625962145335, volume: 0.24583211465340746,
  height: 0.8734177215189873}
- {id: 3, label: LEG_B, length: 0.23718700590952402, volume: 0.19077215560105298,
  height: 0.25949367088607594}
- {id: 4, label: LOWBODY, length: 0.019502999438037127, volume: 0.027127815150628842,
  height: 0.540084388185654}
- {id: 5, label: LEG_A, length: 0.2639767320567544, volume: 0.19062591400994444, height: 0.23720418271876711}
- {id: 6, label: LOWARM_A, length: 0.11250273606401237, volume: 0.10719508628253877,
  height: 0.5897796530707922}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
