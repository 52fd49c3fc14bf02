# Recarga do Cartão Transporte da Transporte Exemplo (dados fictícios). Formato:
# docs/dialogue-scripts.md; o contrato com o sistema da empresa: docs/host-api.md.
service: Transporte Exemplo
presenter: default
look: { primary: "#1F4E9A", accent: "#FFC94A", background: "#E8EDF5" }
voice: { rate: 1.0 }
timeouts: { reprompt_s: 12, more_time_s: 30, reset_s: 60 }
# Without a host in kiosk.conf, the calls are answered from the demo data (docs/host-api.md).
data: data/recarga-demo.yaml
lists:
  recargas:
    item: "em {data:day_month}, {valor:money}"
    say_at_most: 3
    join: "; "
    if_empty: "nenhuma recarga neste mês"
start: inicio

nodes:
  inicio:
    say: "{saudacao}! Eu sou a Ana, da Transporte Exemplo. Vamos recarregar o seu cartão?"
    options:
      - { key: 1, label: "Recarregar o cartão", next: aproxime }
      - { key: 2, label: "Últimas recargas", next: aproxime_consulta }
      - { key: 9, label: "Falar com um atendente", next: atendente }
    noinput: "Escolha uma opção na tela ou no teclado. Se preferir, toque em Falar com um atendente."
    nomatch: "Essa opção não existe. Escolha uma das opções da tela."
    fail: atendente

  mais:
    say: "Posso ajudar em mais alguma coisa?"
    options:
      - { key: 1, label: "Recarregar o cartão", next: aproxime }
      - { key: 2, label: "Últimas recargas", next: aproxime_consulta }
      - { key: 0, label: "Encerrar", next: despedida }
    noinput: "Escolha uma opção, ou toque em Encerrar."
    fail: despedida

  # The card reader answers when a card is laid on it (a long poll); the card's number comes
  # back masked, as a typed secret is.
  aproxime:
    say: "Aproxime o cartão transporte do leitor, abaixo da tela."
    wait:
      service: leitor_cartao
      receive: [numero_cartao, tipo, creditos]
      secret: [numero_cartao]
      timeout_s: 40
    next: cartao_lido
    on: { cartao_invalido: cartao_invalido, timeout: sem_cartao, cancelled: cancelado }

  # The card's type, as the reader says it: a student's card has a monthly limit.
  cartao_lido:
    say: "Li o cartão {numero_cartao}."
    switch: { on: tipo, cases: { estudante: estudante }, default: valor }

  estudante:
    say: "É um cartão de estudante: você ainda pode recarregar {creditos:count vez/vezes} este mês."
    next: valor

  valor:
    say: "Quanto você quer recarregar?"
    options:
      - { key: 1, label: "R$ 10,00", set: { valor: "10,00" }, next: confirma }
      - { key: 2, label: "R$ 20,00", set: { valor: "20,00" }, next: confirma }
      - { key: 3, label: "R$ 50,00", set: { valor: "50,00" }, next: confirma }
      - { key: 4, label: "Outro valor", next: outro_valor }
    noinput: "Escolha um valor na tela ou no teclado."
    fail: atendente

  # An amount typed as on a card machine: the cents come in from the right (3 0 0 0 is R$ 30,00).
  outro_valor:
    ask: { slot: valor, kind: money, min: "4,40", max: "200" }
    say: "Digite o valor da recarga, de R$ 4,40 a R$ 200,00. Os centavos entram pela direita."
    noinput: "Digite o valor no teclado. Para trinta reais, tecle três, zero, zero, zero."
    nomatch: "A recarga vai de R$ 4,40 a R$ 200,00. Digite o valor de novo."
    fail: atendente
    next: confirma

  confirma:
    say: "Recarga de {valor:money} no cartão {numero_cartao}. Posso cobrar?"
    options:
      - { key: 1, label: "Sim, pagar", next: pagamento }
      - { key: 2, label: "Não", next: cancelado }
    noinput: "Toque em Sim, pagar, ou em Não."
    fail: cancelado

  # The PIN pad: the customer may still give up here; nothing is charged until it answers ok.
  pagamento:
    say: "Insira ou aproxime o seu cartão de débito no leitor de pagamento e digite a senha nele."
    wait: { service: pagamento, send: [valor], receive: [autorizacao], timeout_s: 90 }
    next: creditando
    on: { recusado: pagamento_recusado, timeout: pagamento_expirado, cancelled: cancelado }

  # Paid: the credit is written on the card, and that is not cancelled halfway.
  creditando:
    say: "Pagamento aprovado. Estou gravando a recarga; deixe o cartão no leitor."
    call:
      service: creditar
      send: [numero_cartao, valor, autorizacao]
      receive: [saldo_cartao]
      cancel: false
      timeout_s: 30
    next: creditado
    on:
      falha_credito: { next: credito_falhou, receive: [protocolo] }
      invalid: credito_incerto
      timeout: credito_incerto
      error: credito_incerto

  creditado:
    say: "Pronto! Recarga de {valor:money} gravada. O saldo do cartão agora é de {saldo_cartao:money}."
    next: mais

  credito_falhou:
    say: >-
      Não consegui gravar a recarga no cartão. O valor será estornado no seu cartão de débito.
      Anote o protocolo: {protocolo:digits}.
    next: mais

  credito_incerto:
    say: "Não tenho a confirmação da recarga. Um atendente vai conferir o seu pagamento."
    next: atendente

  aproxime_consulta:
    say: "Aproxime o cartão transporte do leitor, abaixo da tela."
    wait: { service: leitor_cartao, receive: [numero_cartao], secret: [numero_cartao], timeout_s: 40 }
    next: consulta
    on: { cartao_invalido: cartao_invalido, timeout: sem_cartao, cancelled: inicio }

  consulta:
    say: "Vou buscar as últimas recargas."
    call: { service: recargas, send: [numero_cartao], receive: [recargas], idempotent: true }
    next: lista
    on: { error: sistema_fora }

  lista:
    say: "As últimas recargas do cartão {numero_cartao} foram: {recargas:list}."
    next: mais

  cartao_invalido:
    say: "Não consegui ler esse cartão. Confira se é um cartão transporte."
    next: mais

  sem_cartao:
    say: "Não encontrei nenhum cartão no leitor."
    next: mais

  pagamento_recusado:
    say: "O pagamento não foi aprovado. Nada foi cobrado."
    next: mais

  pagamento_expirado:
    say: "O leitor de pagamento não respondeu. Nada foi cobrado."
    next: mais

  cancelado:
    say: "Recarga cancelada. Nada foi cobrado."
    next: mais

  sistema_fora:
    say: "O sistema está fora do ar agora. Tente mais tarde, por favor."
    next: mais

  atendente:
    say: "Vou chamar um atendente. Aguarde aqui, por favor."
    handoff: true

  despedida:
    say: "Obrigada! Boa viagem."
    end: true
