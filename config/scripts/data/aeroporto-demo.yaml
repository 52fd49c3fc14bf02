# Valores de demonstração, fictícios, do roteiro aeroporto.yaml: o que o sistema da companhia
# responde (sem host no kiosk.conf, o kiosk responde daqui; `rosto demo-host` também). As
# respostas de um serviço saem cada uma na sua vez. Formato: docs/host-api.md.
peso_mala: "23"
peso_mao: "10"
services:
  reserva:
    - { when: { localizador: "AB12CD" }, outcome: check_in_feito }
    - { outcome: nao_encontrada }
    - outcome: ok
      values: { voo: "VE 1234", destino: "Recife", horario: "14h30", data_voo: "20/12/2026" }
    - { outcome: check_in_feito }
    - outcome: ok
      delay_s: 1.5
      values: { voo: "VE 2040", destino: "Porto Alegre", horario: "8h", data_voo: "21/12/2026" }
  assentos:
    - { outcome: ok, values: { poltrona_janela: "12A", poltrona_corredor: "12C" } }
    - { outcome: lotado }
  emitir_cartao:
    - { outcome: ok, values: { embarque: "13h50", portao: "7" } }
  cartao_impresso:
    - { outcome: ok, delay_s: 3 }
    - { outcome: sem_papel, delay_s: 2 }
