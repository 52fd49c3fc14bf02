#Cartão vo."
      - "Não encontrei esse código. Confira e digite de novo."
    fail: atendentros e está no seu e-mail."
    noinput:
      - "Estou aguardando o código da reserva."
      - "O código está na confirmação da compra. Se não o encontrar, um atendente pode ajudar."
  , label: "Corredor", next: assento_corredor }
      - { key: 3, label: "Manter o assento", next: bagagem }
    noinput: "Escolha janela, corredor ou manter o assento."

  assento_janela:
    say: "Pronto. Reservei a poltrona {poltrona_janela}, na janela."
    next: bagagem
��ߛssento_corredor:
"
