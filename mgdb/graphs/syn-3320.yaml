id: syn-3320
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.029828838978136533, volume: 0.002311796087729698,
  height: 0.6050135501355013}
- {id: 1, label: UNLABELED, length: 0.028290073730009222, volume: 0.0018968583283935985,
  height: 0.6151761517615177}
- {id: 2, label: ARM_B, length: 0.13083662006809926, volume: 0.08209839952578543,
  height: 0.7665040650406503}
- {id: 3, label: LEG_B, length: 0.24062555464424218, volume: 0.22833432128037942,
  height: 0.2501150483202944}
- {id: 4, label: LOWBODY, length: 0.06799678049497493, volume: 0.18790752815649084,
  height: 0.6529471544715447}
- {id: 5, label: BODY, length: 0.014227014225125692, volume: 0.02110254890337878,
  height: 0.7696476964769648}
- {id: 6, label: LEG_A, length: 0.24508178066715725, volume: 0.23580320094842921,
  height: 0.26390243902439026}
- {id: 7, label: HEAD, length: 0.08835474506820104, volume: 0.12934202726733848, height: 0.8919554985023536}
- {id: 8, label: ARM_A, length: 0.15475859212405388, volume: 0.11120331950207471,
  height: 0.7000280347631063}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 8]
