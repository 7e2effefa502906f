id: syn-4165
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 780
nodes:
- {id: 0, label: ARM_A, length: 0.15044458977604644, volume: 0.09020418712845697,
  height: 0.6977237654320987}
- {id: 1, label: LEG_A, length: 0.19330022799514215, volume: 0.12212457999483071,
  height: 0.22670250896057353}
- {id: 2, label: BODY, length: 0.018940579365357188, volume: 0.012277074179374516,
  height: 0.808641975308642}
- {id: 3, label: HEAD, length: 0.08213173725700229, volume: 0.12251227707417939, height: 0.9163105413105413}
- {id: 4, label: BODY_LEGS, length: 0.1817180329309875, volume: 0.421555957611786,
  height: 0.6041666666666667}
- {id: 5, label: LEG_B, length: 0.20369379156278955, volume: 0.11553372964590335,
  height: 0.18531746031746033}
- {id: 6, label: ARM_B, length: 0.1697710411126748, volume: 0.11579219436546911, height: 0.6973180076628352}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
