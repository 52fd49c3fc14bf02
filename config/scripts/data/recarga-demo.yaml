# Valores de demonstração, fictícios, do roteiro recarga.yaml: o que os dispositivos do terminal
# e o sistema da empresa respondem (sem host no kiosk.conf, o kiosk responde daqui; `rosto
# demo-host` também). As respostas de um serviço saem cada uma na sua vez. Formato:
# docs/host-api.md.
services:
  leitor_cartao:
    - { outcome: ok, values: { numero_cartao: "3087654321", tipo: "comum", creditos: "3" }, delay_s: 2 }
    - { outcome: ok, values: { numero_cartao: "3087654321", tipo: "estudante", creditos: "1" }, delay_s: 1.5 }
    - { outcome: cartao_invalido, delay_s: 1 }
    # nobody lays a card on the reader: the answer comes after the wait's 40 s
    - { outcome: ok, values: { numero_cartao: "3012340078", tipo: "comum", creditos: "2" }, delay_s: 41 }
  pagamento:
    - { outcome: ok, values: { autorizacao: "A81273" }, delay_s: 6 }
    - { outcome: recusado, delay_s: 5 }
    - { outcome: ok, values: { autorizacao: "A81290" }, delay_s: 4 }
    - { outcome: ok, values: { autorizacao: "A81301" }, delay_s: 95 }
  creditar:
    - { outcome: ok, values: { saldo_cartao: "32,40" }, delay_s: 2 }
    - { outcome: falha_credito, values: { protocolo: "2026120431" }, delay_s: 2 }
    # no answer within the credit's 30 s: whether the card was written is not known
    - { outcome: ok, values: { saldo_cartao: "12,40" }, delay_s: 31 }
  recargas:
    - outcome: ok
      lists:
        recargas:
          - { data: "05/12/2026", valor: "20,00" }
          - { data: "28/11/2026", valor: "10,00" }
          - { data: "02/11/2026", valor: "50,00" }
          - { data: "15/10/2026", valor: "20,00" }
    - { outcome: ok, lists: { recargas: [] } }
    - { outcome: error }
