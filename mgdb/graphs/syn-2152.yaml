id: syn-2152
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14805443095228815, volume: 0.09598729792147805,
  height: 0.715587044534413}
- {id: 1, label: LEG_B, length: 0.2543759311557163, volume: 0.22185334872979212, height: 0.28384820747520967}
- {id: 2, label: BODY, length: 0.08620824965583977, volume: 0.1537961893764434, height: 0.6902412280701755}
- {id: 3, label: HEAD_UPARM, length: 0.09617569742576335, volume: 0.1844688221709007,
  height: 0.894736842105263}
- {id: 4, label: ARM_A, length: 0.11095580981722397, volume: 0.12038106235565818,
  height: 0.6215886939571148}
- {id: 5, label: LEG_A, length: 0.25819117755440424, volume: 0.22048210161662815,
  height: 0.28356216628527836}
- {id: 6, label: UNLABELED, length: 0.01696577455131432, volume: 0.0010825635103926096,
  height: 0.5328947368421052}
- {id: 7, label: UNLABELED, length: 0.029072928887449875, volume: 0.0019486143187066973,
  height: 0.5197368421052632}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
