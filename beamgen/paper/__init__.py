"""The paper's model: the frequency equation of Abassi, El Baroudi & Razafimahery (2016), as
derived here (its (F.1)-(F.3) as the entire D = det M9 exp(log_scale)), solved per fluid
wavenumber index n with certified roots.

model (TankModel: D, D'/D and the paper's M from the generated code), solver (the certified
spectrum), index_range (which indices can hold roots), continuation (tracking along a
parameter, mode kinds), shapes (mode shapes and fluid fields), rigid_tank (the tank with no
beam), table1 (the paper's Table 1 and the errata found in it).
"""
