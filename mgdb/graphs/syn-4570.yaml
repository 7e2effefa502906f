id: syn-4570
topology: ARM+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 375
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.11775543458181043, volume: 0.17121609798775153,
  height: 0.9123002601263471}
- {id: 1, label: BODY_UPARM, length: 0.09338767782261935, volume: 0.11889763779527558,
  height: 0.7501097935880544}
- {id: 2, label: ARM_A, length: 0.20865551641857488, volume: 0.09133858267716535,
  height: 0.7373737373737372}
- {id: 3, label: LOWARM_A, length: 0.12892980860790665, volume: 0.07996500437445318,
  height: 0.6399108138238574}
- {id: 4, label: BODY_LEGS, length: 0.4512715625690888, volume: 0.5385826771653542,
  height: 0.32782608695652177}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
