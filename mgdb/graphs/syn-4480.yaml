id: syn-4480
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1995
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1995
nodes:
- {id: 0, label: ARM_A, length: 0.14521128268157557, volume: 0.07471214613453381,
  height: 0.6783177038931517}
- {id: 1, label: BODY_ARM, length: 0.10060977149850132, volume: 0.1266557008051251,
  height: 0.6674098848011892}
- {id: 2, label: BODY_LEGS, length: 0.37838884151840674, volume: 0.20500389576660027,
  height: 0.15338164251207728}
- {id: 3, label: BODY_LEGS, length: 0.1203216883975146, volume: 0.2216258332611895,
  height: 0.44927536231884063}
- {id: 4, label: HEAD_UPARM, length: 0.14975912700804053, volume: 0.2836118085014285,
  height: 0.8937198067632851}
- {id: 5, label: LOWARM_A, length: 0.10570928889596128, volume: 0.08839061553112285,
  height: 0.5703933747412009}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 5]
