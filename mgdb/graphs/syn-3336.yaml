id: syn-3336
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_B, length: 0.07997364919849347, volume: 0.09162135297900954,
  height: 0.6227994227994227}
- {id: 1, label: LEG_B, length: 0.24089633896634027, volume: 0.22159854996199502,
  height: 0.2910271546635183}
- {id: 2, label: BODY, length: 0.04339145593326343, volume: 0.06659650353739112, height: 0.7032227032227032}
- {id: 3, label: LOWBODY, length: 0.042533786326423684, volume: 0.04736011226100685,
  height: 0.6044372294372294}
- {id: 4, label: LEG_A, length: 0.2281017920661719, volume: 0.1797930187686371, height: 0.250621718706825}
- {id: 5, label: HEAD_UPARM, length: 0.09207613125905836, volume: 0.19645676197158396,
  height: 0.8766233766233766}
- {id: 6, label: ARM_A, length: 0.0912317210285929, volume: 0.09910542010173655, height: 0.7388167388167387}
- {id: 7, label: LOWBODY, length: 0.06598405361450337, volume: 0.05086826872478513,
  height: 0.6115702479338844}
- {id: 8, label: LOWARM_A, length: 0.1158110716071526, volume: 0.04660001169385489,
  height: 0.5484061393152301}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 7]
- [1, 8]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 7]
- [4, 8]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
