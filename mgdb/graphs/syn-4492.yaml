id: syn-4492
topology: ARM*2+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2895
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2895
nodes:
- {id: 0, label: LEG_A, length: 0.052081432457071995, volume: 0.017705613577023497,
  height: 0.4240196078431372}
- {id: 1, label: LEG_B, length: 0.16116282040011445, volume: 0.10615208877284595,
  height: 0.23529411764705882}
- {id: 2, label: LEG_A, length: 0.05722120122026357, volume: 0.07245430809399477,
  height: 0.549745824255628}
- {id: 3, label: LEG_B, length: 0.22710320685326385, volume: 0.2029210182767624, height: 0.31392354921766685}
- {id: 4, label: BODY_LEGS, length: 0.08342053420043677, volume: 0.18407310704960833,
  height: 0.7293028322440088}
- {id: 5, label: ARM_B, length: 0.14577763673367228, volume: 0.09799281984334203,
  height: 0.6872549019607843}
- {id: 6, label: ARM_A, length: 0.1541681923822674, volume: 0.12353133159268928, height: 0.6956115779645192}
- {id: 7, label: HEAD_UPARMS_BODY, length: 0.11906497575290972, volume: 0.19516971279373369,
  height: 0.9183006535947713}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
