id: syn-1697
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1877900558742733, volume: 0.09837806526356438, height: 0.8583850931677018}
- {id: 1, label: BODY, length: 0.07851737072116764, volume: 0.19299092488897468, height: 0.6313405797101449}
- {id: 2, label: HEAD, length: 0.0820813196700119, volume: 0.1221278239042286, height: 0.8832054560954818}
- {id: 3, label: LEG_B, length: 0.238070927072444, volume: 0.25757868314346394, height: 0.2615436467812605}
- {id: 4, label: ARM_A, length: 0.1908220833631864, volume: 0.09577138443715003, height: 0.8583850931677018}
- {id: 5, label: LEG_A, length: 0.22271824329891668, volume: 0.23315311836261826,
  height: 0.2732919254658385}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
