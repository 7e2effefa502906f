id: syn-3382
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 1
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.178206835280116, volume: 0.1785245314551749, height: 0.7734375000000001}
- {id: 1, label: BODY, length: 0.073349755345395, volume: 0.10964545780112213, height: 0.7368421052631579}
- {id: 2, label: LEG_B, length: 0.22018253184354875, volume: 0.1811507699653814, height: 0.2595347063310449}
- {id: 3, label: LOWARM_A, length: 0.0134846888065403, volume: 0.011459949862719351,
  height: 0.6301169590643274}
- {id: 4, label: UNLABELED, length: 0.011558304691320248, volume: 0.0035812343320997973,
  height: 0.8421052631578947}
- {id: 5, label: HEAD, length: 0.07285249301809883, volume: 0.11937447773665992, height: 0.9331983805668015}
- {id: 6, label: LOWBODY, length: 0.017977831220456732, volume: 0.019577414348812227,
  height: 0.5855263157894736}
- {id: 7, label: LEG_A, length: 0.2197968129302043, volume: 0.18365763399785126, height: 0.27013556618819773}
- {id: 8, label: ARM_A, length: 0.19259074686431985, volume: 0.19302853050017907,
  height: 0.7955366357069142}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 6]
- [2, 7]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 8]
- [5, 8]
- [6, 7]
- [6, 8]
