id: syn-3328
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17644457323751633, volume: 0.1089792336940626, height: 0.5443453161899764}
- {id: 1, label: HEAD, length: 0.11253535578639827, volume: 0.1274641708101784, height: 0.7559746079163555}
- {id: 2, label: BODY, length: 0.08562579248792247, volume: 0.2118163205615677, height: 0.5487864077669903}
- {id: 3, label: ARM_A, length: 0.09231733548715448, volume: 0.0910792629423808, height: 0.7332524271844659}
- {id: 4, label: LEG_B, length: 0.23066097497328542, volume: 0.2479087452471483, height: 0.2450028555111365}
- {id: 5, label: LOWARM_A, length: 0.08244536958260441, volume: 0.02035682948230477,
  height: 0.912621359223301}
- {id: 6, label: LEG_A, length: 0.21997059844511857, volume: 0.19239543726235742,
  height: 0.22409352090350698}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
