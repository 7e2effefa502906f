id: syn-2622
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 1
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.09863789844927946, volume: 0.020434092112228693,
  height: 0.7911646586345381}
- {id: 1, label: ARM_B, length: 0.03938168992763883, volume: 0.011328745367919533,
  height: 0.8487282463186078}
- {id: 2, label: ARM_A, length: 0.019521666491704618, volume: 0.012069878242456325,
  height: 0.8385542168674699}
- {id: 3, label: ARM_B, length: 0.035248830186982834, volume: 0.06109052408681843,
  height: 0.82960413080895}
- {id: 4, label: LEG_B, length: 0.21807653349531028, volume: 0.2333509793541556, height: 0.2845227062094532}
- {id: 5, label: LOWBODY, length: 0.0513333447719178, volume: 0.13425092641609318,
  height: 0.6569611780455152}
- {id: 6, label: LEG_A, length: 0.2159285486838582, volume: 0.25113816834303865, height: 0.34282584884994516}
- {id: 7, label: LOWBODY, length: 0.059729948793562034, volume: 0.02943356273160402,
  height: 0.6842755637936364}
- {id: 8, label: BODY, length: 0.02887437331047668, volume: 0.041079936474325035,
  height: 0.7657295850066934}
- {id: 9, label: HEAD, length: 0.07129668197832134, volume: 0.11519322392800423, height: 0.9088855421686748}
- {id: 10, label: ARM_A, length: 0.16197048391094798, volume: 0.09062996294335626,
  height: 0.7583059510770354}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 8]
- [3, 9]
- [3, 10]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
- [8, 9]
- [8, 10]
- [9, 10]
