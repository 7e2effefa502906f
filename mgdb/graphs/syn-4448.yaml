id: syn-4448
topology: ARM+BODY_UPARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_A, length: 0.12330610603262565, volume: 0.11755273220673493,
  height: 0.6547619047619045}
- {id: 1, label: BODY_UPARM, length: 0.08927481818851386, volume: 0.17059331441963738,
  height: 0.6617604617604618}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.11311919160515707, volume: 0.21524608363142964,
  height: 0.882661198450672}
- {id: 3, label: LEG_B, length: 0.29611098227660415, volume: 0.23843591957567534,
  height: 0.2688311688311688}
- {id: 4, label: LEG_A, length: 0.27591293594263094, volume: 0.18650548908350809,
  height: 0.2511743575573362}
- {id: 5, label: LOWARM_A, length: 0.10227596595446835, volume: 0.07166646108301468,
  height: 0.5422077922077921}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
